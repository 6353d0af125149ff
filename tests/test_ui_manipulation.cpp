// The GUI's direct-manipulation maths without a window: a hand-built pinhole camera (closed
// forms for where a point lands on screen), rays, picking, view-plane and axis drags, the
// sphere drag of an arrow tip, snapping, the model-scaled table step, constrained coordinates.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "Manipulation.hpp"
#include "Pull.hpp"
#include "Format.hpp"
#include "Scene.hpp"
#include "SolverWorker.hpp"
#include "TestHelpers.hpp"

using namespace ancf;
using namespace ancf::ui;

namespace {

std::string scenePath(const std::string& n) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + n + ".json"; }

// Camera at (0, 0, kEye) looking down −z, y up; vertical field of view fov; OpenGL projection.
constexpr double kEye = 5, W = 800, H = 600;
const double fov = 30.0 * M_PI / 180, f = 1 / std::tan(fov / 2), nearZ = 0.1, farZ = 100;

ViewProjection camera() {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view(2, 3) = -kEye;  // world z = kEye → eye z = 0
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = f / (W / H);
  proj(1, 1) = f;
  proj(2, 2) = (farZ + nearZ) / (nearZ - farZ);
  proj(2, 3) = 2 * farZ * nearZ / (nearZ - farZ);
  proj(3, 2) = -1;
  ViewProjection vp;
  vp.worldToClip = proj * view;
  vp.width = W;
  vp.height = H;
  return vp;
}

/// Closed form: pixel of world point (x, y, z) for this camera.
Eigen::Vector2d pixel(double x, double y, double z) {
  const double depth = kEye - z;
  return {(f / (W / H) * x / depth + 1) * 0.5 * W, (1 - f * y / depth) * 0.5 * H};
}

double distanceToRay(const Ray& r, const Vec3& p) { return (p - r.origin).cross(r.direction).norm(); }

}  // namespace

TEST(Manipulation, ProjectsAsTheClosedFormPinholeAndRaysGoBack) {
  const ViewProjection vp = camera();
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, -0.7, 1.2), Vec3(-2, 1, -3)}) {
    const Eigen::Vector3d s = project(vp, p);
    const Eigen::Vector2d want = pixel(p.x(), p.y(), p.z());
    EXPECT_NEAR(s.x(), want.x(), 1e-9);
    EXPECT_NEAR(s.y(), want.y(), 1e-9);
    EXPECT_GT(s.z(), -1);
    EXPECT_LT(s.z(), 1);
    EXPECT_LT(distanceToRay(pixelRay(vp, s.x(), s.y()), p), 1e-9);
  }
  EXPECT_NEAR(viewDirection(vp).dot(Vec3(0, 0, -1)), 1.0, 1e-12);
}

TEST(Manipulation, PicksTheNearestHandleOnScreenThenTheNearestToTheCamera) {
  const ViewProjection vp = camera();
  // Two handles on one line of sight (the same pixel), one farther; a third 30 px away.
  const Vec3 nearP(0.5, 0.2, 1.0), farP = nearP * (kEye - (-1.0)) / (kEye - 1.0);  // same ray from the eye
  std::vector<Vec3> h = {Vec3(-1, -1, 0), Vec3(farP.x(), farP.y(), -1.0), nearP};
  const Eigen::Vector3d s = project(vp, nearP);
  EXPECT_NEAR(project(vp, h[1]).x(), s.x(), 1e-9);
  EXPECT_EQ(pickNearest(vp, h, s.x() + 3, s.y() - 2, 8), 2);  // in front wins
  EXPECT_EQ(pickNearest(vp, h, s.x() + 30, s.y(), 8), -1);    // too far from any
  const Eigen::Vector3d s0 = project(vp, h[0]);
  EXPECT_EQ(pickNearest(vp, h, s0.x() + 1, s0.y(), 8), 0);
}

TEST(Manipulation, NodeDragStaysInTheViewPlaneAndFollowsTheMouse) {
  const ViewProjection vp = camera();
  const Vec3 anchor(0.2, 0.1, 0.5);
  const Eigen::Vector3d s = project(vp, anchor);
  const Vec3 r = dragInViewPlane(vp, anchor, s.x(), s.y(), s.x() + 40, s.y() - 25);
  EXPECT_NEAR(r.z(), anchor.z(), 1e-12);  // the view plane is z = const for this camera
  const Eigen::Vector3d s1 = project(vp, r);
  EXPECT_NEAR(s1.x(), s.x() + 40, 1e-9);
  EXPECT_NEAR(s1.y(), s.y() - 25, 1e-9);
  // Closed form: a pixel at depth kEye − z is 2 (kEye − z) / (f H) world units.
  EXPECT_NEAR(r.x() - anchor.x(), 40 * 2 * (kEye - anchor.z()) / (f * H), 1e-9);
}

TEST(Manipulation, AxisDragChangesOneCoordinate) {
  const ViewProjection vp = camera();
  const Vec3 anchor(0.2, 0.1, 0.5);
  const Eigen::Vector3d s = project(vp, anchor);
  const Vec3 rd = dragAlongAxis(vp, anchor, 0, s.x(), s.y(), s.x() + 40, s.y() - 25);
  EXPECT_DOUBLE_EQ(rd.y(), anchor.y());
  EXPECT_DOUBLE_EQ(rd.z(), anchor.z());
  EXPECT_GT(rd.x(), anchor.x());
  const Vec3 rx = dragAlongAxis(vp, anchor, 0, s.x(), s.y(), s.x() + 40, s.y());  // along the line on screen
  EXPECT_NEAR(rx.x() - anchor.x(), 40 * 2 * (kEye - anchor.z()) / (f * H), 1e-9);
  // z is seen end on by this camera: the drag cannot say how far, nothing changes.
  const Vec3 rz = dragAlongAxis(vp, anchor, 2, s.x(), s.y(), s.x() + 40, s.y() - 25);
  EXPECT_LT((rz - anchor).norm(), 1e-9);
}

TEST(Manipulation, SphereDragPutsTheTipUnderTheMouseOnTheSphere) {
  const ViewProjection vp = camera();
  const Vec3 c(0.1, -0.2, 0.3);
  const double R = 0.4;
  const Eigen::Vector3d sc = project(vp, c);
  const Vec3 p = sphereDrag(vp, c, R, sc.x() + 30, sc.y() + 10, true);
  EXPECT_NEAR((p - c).norm(), R, 1e-12);
  EXPECT_GT(p.z(), c.z());  // the front, facing the camera at +z
  EXPECT_NEAR(project(vp, p).x(), sc.x() + 30, 1e-8);
  EXPECT_NEAR(project(vp, p).y(), sc.y() + 10, 1e-8);
  const Vec3 back = sphereDrag(vp, c, R, sc.x() + 30, sc.y() + 10, false);
  EXPECT_LT(back.z(), c.z());
  // Far outside the silhouette: on the sphere, at the rim (perpendicular to the ray).
  const Vec3 rim = sphereDrag(vp, c, R, sc.x() + 500, sc.y(), true);
  EXPECT_NEAR((rim - c).norm(), R, 1e-12);
  EXPECT_LT(std::abs((rim - c).normalized().dot(pixelRay(vp, sc.x() + 500, sc.y()).direction)), 0.3);
  EXPECT_GT(rim.x(), c.x());
}

TEST(Manipulation, GradientDragKeepsLengthOrDirectionAndSnaps) {
  const ViewProjection vp = camera();
  const Vec3 r(0, 0, 0), g0(1, 0, 1);
  const double scale = 0.25;
  const Eigen::Vector3d tip = project(vp, r + scale * g0);
  const Vec3 g = dragGradient(vp, r, g0, scale, tip.x() - 20, tip.y() - 30, false, false);
  EXPECT_NEAR(g.norm(), g0.norm(), 1e-12);
  EXPECT_GT((g - g0).norm(), 0.05);
  EXPECT_NEAR(project(vp, r + scale * g).x(), tip.x() - 20, 1e-8);
  EXPECT_NEAR(project(vp, r + scale * g).y(), tip.y() - 30, 1e-8);
  const Vec3 gl = dragGradient(vp, r, g0, scale, tip.x() + 25, tip.y(), true, false);  // Shift
  EXPECT_NEAR(gl.normalized().dot(g0.normalized()), 1.0, 1e-12);
  EXPECT_GT(gl.norm(), g0.norm());
  const Vec3 gs = dragGradient(vp, r, g0, scale, tip.x() - 20, tip.y() - 30, false, true);  // Ctrl
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(gs[c] / 0.05, std::round(gs[c] / 0.05), 1e-9) << gs.transpose();
  EXPECT_NEAR((gs - g).norm(), 0, 0.05);
  const Vec3 gls = dragGradient(vp, r, g0, scale, tip.x() + 25, tip.y(), true, true);  // Shift+Ctrl
  EXPECT_NEAR(gls.norm() / 0.05, std::round(gls.norm() / 0.05), 1e-9);
}

TEST(Manipulation, SnapsToMultiplesWithoutNegativeZero) {
  EXPECT_EQ(snap(0.026, 0.05), 0.05);
  EXPECT_NEAR(snap(1.12, 0.05), 1.1, 1e-15);
  EXPECT_FALSE(std::signbit(snap(-0.024, 0.05)));
  EXPECT_NEAR(snap(-0.976, 0.05), -1.0, 1e-15);
}

TEST(Manipulation, TableDragStepScalesWithTheModel) {
  const Scene plate = loadSceneFile(scenePath("clamped-plate-pressure"));
  const double L = plate.model.mesh.lengthScale();
  EXPECT_NEAR(L, 1.0 / 32, 1e-12);
  EXPECT_NEAR(tableDragStep(0, L, false), 0.01 / 32, 1e-15);  // r.x
  EXPECT_NEAR(tableDragStep(5, L, false), 0.01, 1e-15);       // r_x.z: dimensionless
  EXPECT_NEAR(tableDragStep(2, L, true), 0.001 / 32, 1e-15);  // fine
}

TEST(Manipulation, ConstrainedCoordinatesAreNotFree) {
  const Scene pend = loadSceneFile(scenePath("pendulum-1element"));
  const auto r0 = freeComponents(pend.model, 0, 0), rx0 = freeComponents(pend.model, 0, 1);
  EXPECT_FALSE(r0[0] || r0[1] || r0[2]);  // the spherical joint fixes r of node 0
  EXPECT_TRUE(rx0[0] && rx0[1] && rx0[2]);
  EXPECT_EQ(keepFixed(r0, Vec3(1, 2, 3), Vec3(4, 5, 6)), Vec3(1, 2, 3));
  EXPECT_NE(handleDescription(pend.model, pend.model.initialPositions, {0, 0}).find("fixed by a constraint"),
            std::string::npos);
  const Scene fig = loadSceneFile(scenePath("fig2a-reconstruction"));
  const std::string d = handleDescription(fig.model, fig.model.initialPositions, {1, 1});
  EXPECT_EQ(d, "node B (1), r_x = (1, 0, 1), |r_x| = 1.41421") << d;
  const auto h = handlePositions(fig.model.initialPositions, 4, 0.25);
  EXPECT_EQ(h[4 * 1 + 1], Vec3(1, 0, 0) + 0.25 * Vec3(1, 0, 1));
}

TEST(Manipulation, PlaybackIndexFollowsTheClockAtTheChosenSpeed) {
  const std::vector<double> t = {0, 0.005, 0.01, 0.015, 0.02, 0.025};
  EXPECT_EQ(playbackIndex(t, 0, 1.0, 0.012), 2);   // real time: t = 0.012 shows 0.01
  EXPECT_EQ(playbackIndex(t, 0, 0.1, 0.12), 2);    // ×0.1: 0.12 s of wall time is 0.012 s
  EXPECT_EQ(playbackIndex(t, 0, 10, 0.0015), 3);   // ×10
  EXPECT_EQ(playbackIndex(t, 0.01, 1.0, 0.0), 2);  // from where the slider was
  EXPECT_EQ(playbackIndex(t, 0, 1.0, 0.015), 3);   // exactly on a snapshot: that one
  EXPECT_EQ(playbackIndex(t, 0, 1.0, 5.0), 5);     // past the end: the last
  EXPECT_EQ(playbackIndex(t, 0, 0.0, 0.0), 5);     // as fast as it computes: the newest
  EXPECT_EQ(playbackIndex({}, 0, 1.0, 1.0), -1);
}

// A failed run's status names the last frame the GUI stored, not the solver's last good state
// between two output steps, which it never stored (issue 23, item 28).
TEST(SolverWorker, AFailureNamesTheLastStoredFrame) {
  EXPECT_EQ(ui::failureAsShown("element 2 is inverted (last good state: t = 0.4625)", true, 0.46),
            "element 2 is inverted (the last stored frame: t = 0.46)");
  EXPECT_EQ(ui::failureAsShown("no convergence (last good state: t = 0)", false, 0),
            "no convergence (no frame stored)");
  EXPECT_EQ(ui::failureAsShown("no convergence", true, 0.1), "no convergence");
  ui::SolverWorker w;
  w.start(loadSceneFile(scenePath("pendulum-3element"), {"analysis.t_end=0.6", "analysis.inversion=\"stop\""}));
  for (int i = 0; i < 6000 && w.running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_FALSE(w.running());
  const auto frames = w.takeNew();
  ASSERT_FALSE(frames.empty());
  const std::string status = w.lastStatus();
  EXPECT_EQ(status.find("last good state"), std::string::npos) << status;
  EXPECT_NE(status.find("(the last stored frame: t = " + formatNumber(frames.back()->t, 4) + ")"), std::string::npos)
      << status;
}

// The program itself, on Qt's offscreen platform: with a bad scene it does not end at once but
// waits on its dialog (before: exit 2 at once, stderr only). That the wait is the dialog, with the
// file's name in it, is tested in the GUI tests' process: GuiCommandLine.ABadSceneIsSaidInADialogToo
// (tests/test_ui_open.cpp, under Xvfb).
TEST(GuiCommandLine, TheProgramWaitsOnTheDialogOfABadScene) {
  const std::string dir = std::string(ANCF_BINARY_DIR) + "/test-out";
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/gui-bad-scene.log";
  const std::string cmd = "timeout 4 env QT_QPA_PLATFORM=offscreen " + std::string(ANCF_BINARY_DIR) +
                          "/app/ancf-gui /nonexistent/scene.json > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 124) << "ended without waiting on a dialog";
  const std::string text = ancf::test::readFile(log);
  EXPECT_NE(text.find("/nonexistent/scene.json"), std::string::npos) << text;
}

// The pull's pick (Pull.hpp) on a zoomed-in plate: a press between the 9 × 9 samples of an
// element, farther than the pick radius from all of them, grabs the material point under the
// mouse (before, only presses within the radius of a sample did); a press off the plate, far
// from it, grabs nothing.
TEST(Manipulation, APressBetweenThePickSamplesGrabsThePointUnderTheMouse) {
  const Scene plate = loadSceneFile(scenePath("clamped-plate-pressure"), {"mesh.nx=1", "mesh.ny=1", "output.points=[]"});
  const Model& m = plate.model;
  const ViewProjection vp = camera();                       // the 1 m plate spans about 224 pixels: samples 28 apart
  const Eigen::Vector2d at = pixel(1.0 / 16, 1.0 / 16, 0);  // the middle of the first cell
  for (const Eigen::Vector2d& sample : {pixel(0, 0, 0), pixel(0.125, 0, 0), pixel(0, 0.125, 0), pixel(0.125, 0.125, 0)})
    ASSERT_GT((sample - at).norm(), 12.0) << "the precondition: the mouse is off every sample's radius";
  const std::optional<MaterialPick> p = pickMaterialPoint(m, m.initialPositions, vp, at.x(), at.y());
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->element, 0);
  EXPECT_NEAR(p->xi, 1.0 / 16, 1e-4);
  EXPECT_NEAR(p->eta, 1.0 / 16, 1e-4);
  EXPECT_LT((p->point - Vec3(1.0 / 16, 1.0 / 16, 0)).norm(), 1e-4);
  const Eigen::Vector2d off = pixel(-0.3, 0.5, 0);  // about 67 pixels left of the plate
  EXPECT_FALSE(pickMaterialPoint(m, m.initialPositions, vp, off.x(), off.y()).has_value());
}
