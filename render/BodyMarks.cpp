// Rigid bodies and joints drawn at a state (see BodyMarks.hpp).
#include "BodyMarks.hpp"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkArrowSource.h>
#include <vtkCellData.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>

#include "BodyPolyData.hpp"
#include "ModelMarks.hpp"

namespace ancf::render {

namespace {

BodyShape shapeOf(const Json& body) {
  BodyShape s;
  if (!body.contains("shape") || !body["shape"].is_object()) return s;
  const Json& j = body["shape"];
  const std::string kind = j.value("kind", "");
  if (kind == "box" && j.contains("size")) {
    s.kind = BodyShape::Kind::Box;
    for (int k = 0; k < 3; ++k) s.size[k] = j["size"][static_cast<size_t>(k)].get<double>();
  } else if (kind == "cylinder") {
    s.kind = BodyShape::Kind::Cylinder;
    const double d = 2 * j.value("radius", 0.0);
    s.size = Vec3(d, d, j.value("length", 0.0));
  } else if (kind == "sphere") {
    s.kind = BodyShape::Kind::Sphere;
    s.size = Vec3::Constant(2 * j.value("radius", 0.0));
  }
  return s;
}

/// The extent of a shape along the world direction u at rotation A [m].
double extentAlong(const BodyShape& s, const Mat3& A, const Vec3& u) {
  if (s.kind == BodyShape::Kind::Sphere) return s.size[0];
  double e = 0;
  for (int k = 0; k < 3; ++k) e += std::abs(u.dot(A.col(k))) * s.size[k];
  return e;
}

/// A rotation whose column `c` is the unit vector d (the others completing a right-handed triad).
Mat3 frameAlong(const Vec3& d, int c) {
  const Vec3 u = d.normalized();
  const Vec3 helper = std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 v = u.cross(helper).normalized(), w = u.cross(v);
  Mat3 R;
  R.col(c) = u;
  R.col((c + 1) % 3) = v;
  R.col((c + 2) % 3) = w;
  return R;
}

using Rgb = std::array<unsigned char, 3>;

/// The polydata of a VTK source, transformed by x ↦ R diag(scale) x + t, with its cell arrays.
vtkSmartPointer<vtkPolyData> posed(vtkPolyDataAlgorithm* src, const Mat3& R, const Vec3& t, BodyPart part, int body,
                                   Rgb color, double fade) {
  auto m = vtkSmartPointer<vtkTransform>::New();
  double h[16] = {0};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) h[4 * i + j] = R(i, j);
    h[4 * i + 3] = t[i];
  }
  h[15] = 1;
  m->SetMatrix(h);
  auto f = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  f->SetTransform(m);
  src->Update();
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();  // for a source without its own
  if (src->GetOutput()->GetPointData()->GetNormals()) {
    f->SetInputConnection(src->GetOutputPort());
  } else {
    normals->SetInputConnection(src->GetOutputPort());
    normals->SetFeatureAngle(50);
    normals->SplittingOn();
    f->SetInputConnection(normals->GetOutputPort());
  }
  f->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(f->GetOutput());
  vtkSmartPointer<vtkDataArray> pointNormals = pd->GetPointData()->GetNormals();
  pd->GetPointData()->Initialize();  // only the normals (the sources differ in their other arrays)
  pd->GetPointData()->SetNormals(pointNormals);
  const vtkIdType n = pd->GetNumberOfCells();
  auto partA = vtkSmartPointer<vtkIntArray>::New(), bodyA = vtkSmartPointer<vtkIntArray>::New();
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  partA->SetName("part");
  bodyA->SetName("body");
  rgb->SetName("rgb");
  rgb->SetNumberOfComponents(3);
  for (int k = 0; k < 3; ++k) color[k] = static_cast<unsigned char>(color[k] + fade * (255 - color[k]) + 0.5);
  for (vtkIdType c = 0; c < n; ++c) {
    partA->InsertNextValue(static_cast<int>(part));
    bodyA->InsertNextValue(body);
    rgb->InsertNextTypedTuple(color.data());
  }
  pd->GetCellData()->Initialize();
  pd->GetCellData()->AddArray(partA);
  pd->GetCellData()->AddArray(bodyA);
  pd->GetCellData()->AddArray(rgb);
  return pd;
}

constexpr std::array<Rgb, 4> kBodyColors{{{80, 115, 170}, {190, 120, 50}, {70, 150, 90}, {150, 80, 140}}};
constexpr std::array<Rgb, 3> kTriadColors{{{215, 45, 35}, {35, 155, 55}, {40, 80, 215}}};
constexpr Rgb kJointColor{240, 140, 20}, kAnchorColor{70, 70, 75};

/// A body's shape as a source in body axes (centred on the centre of mass), or null.
vtkSmartPointer<vtkPolyDataAlgorithm> shapeSource(const BodyShape& s, Mat3& R) {
  switch (s.kind) {
    case BodyShape::Kind::Box: {
      auto c = vtkSmartPointer<vtkCubeSource>::New();
      c->SetXLength(s.size[0]);
      c->SetYLength(s.size[1]);
      c->SetZLength(s.size[2]);
      return c;
    }
    case BodyShape::Kind::Cylinder: {
      auto c = vtkSmartPointer<vtkCylinderSource>::New();  // along its y axis: turned onto body z
      c->SetRadius(0.5 * s.size[0]);
      c->SetHeight(s.size[2]);
      c->SetResolution(40);
      R = R * (Mat3() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  // y ↦ z
      return c;
    }
    case BodyShape::Kind::Sphere: {
      auto c = vtkSmartPointer<vtkSphereSource>::New();
      c->SetRadius(0.5 * s.size[0]);
      c->SetThetaResolution(32);
      c->SetPhiResolution(20);
      return c;
    }
    case BodyShape::Kind::None: break;
  }
  return nullptr;
}

}  // namespace

BodySet::BodySet(const Scene& scene) {
  const MultibodySpec& spec = scene.multibody.spec();
  const Json bodies = scene.json.contains("bodies") ? scene.json["bodies"] : Json::array();
  double largest = 0;
  for (size_t b = 0; b < spec.bodies.size(); ++b) {
    shapes_.push_back(b < bodies.size() ? shapeOf(bodies[b]) : BodyShape{});
    largest = std::max(largest, shapes_.back().size.maxCoeff());
  }
  scale_ = std::max(largest, markScale(scene.model));
  for (const JointSpec& j : spec.joints) {
    Joint d{j.kind, j.body2 >= 0 ? j.body2 : j.body1, j.body1 < 0 || j.body2 < 0, j.at, j.axis.normalized()};
    if (d.carrier >= 0) {  // as Multibody::compile: the point and axis in the carrier's axes at t = 0
      const RigidBodySpec& c = spec.bodies[static_cast<size_t>(d.carrier)];
      const Mat3 A0 = quaternionMatrix(c.orientation.normalized());
      d.local = A0.transpose() * (j.at - c.position);
      d.axisLocal = A0.transpose() * d.axisLocal;
    }
    joints_.push_back(d);
  }
  State s;
  scene.multibody.initialize(s);
  q0_ = s.bodies.q;
}

BodyPose BodySet::pose(const VecX& q, int b) const {
  BodyPose p;
  p.r = q.segment<3>(12 * b);  // natural coordinates [r, a1, a2, a3] (Multibody.hpp)
  for (int k = 0; k < 3; ++k) p.A.col(k) = q.segment<3>(12 * b + 3 + 3 * k);
  return p;
}

std::vector<JointMark> BodySet::joints(const VecX& q) const {
  std::vector<JointMark> out;
  for (const Joint& j : joints_) {
    JointMark m{j.kind, j.local, j.axisLocal, j.grounded};
    if (j.carrier >= 0) {
      const BodyPose p = pose(q, j.carrier);
      m.at = p.r + p.A * j.local;
      m.axis = (p.A * j.axisLocal).normalized();
    }
    out.push_back(m);
  }
  return out;
}

double BodySet::triadLength(int b) const {
  const double e = shapes_[static_cast<size_t>(b)].size.maxCoeff();
  return e > 0 ? 0.7 * e : 0.5 * scale_;
}

std::array<double, 6> BodySet::bounds(const VecX& q) const {
  std::array<double, 6> b{0, 0, 0, 0, 0, 0};
  bodiesPolyData(*this, q)->GetBounds(b.data());
  return b;
}

namespace {

/// One joint's marker (and its anchor where it is to the ground): `inside` is the extent along
/// the axis of the carrier's shape where the joint's point lies within it (else 0), so that the
/// marker shows through.
void addJoint(vtkAppendPolyData* all, const JointMark& j, double s, double inside, double fade) {
  const double len = std::max(0.5 * s, 1.3 * inside);
  const Mat3 R = frameAlong(j.axis, 1);  // column 1 (y) along the axis: the cylinder source's
  switch (j.kind) {
    case JointKind::Spherical: {
      auto b = vtkSmartPointer<vtkSphereSource>::New();
      b->SetRadius(0.06 * s);
      b->SetThetaResolution(20);
      b->SetPhiResolution(12);
      all->AddInputData(posed(b, Mat3::Identity(), j.at, BodyPart::Joint, -1, kJointColor, fade));
      break;
    }
    case JointKind::Revolute: {
      auto c = vtkSmartPointer<vtkCylinderSource>::New();
      c->SetRadius(0.04 * s);
      c->SetHeight(len);
      c->SetResolution(24);
      all->AddInputData(posed(c, R, j.at, BodyPart::Joint, -1, kJointColor, fade));
      break;
    }
    case JointKind::Prismatic: {
      auto c = vtkSmartPointer<vtkCubeSource>::New();
      c->SetXLength(0.05 * s);
      c->SetYLength(1.2 * len);
      c->SetZLength(0.05 * s);
      all->AddInputData(posed(c, R, j.at, BodyPart::Joint, -1, kJointColor, fade));
      break;
    }
    case JointKind::Fixed: {
      auto c = vtkSmartPointer<vtkCubeSource>::New();
      c->SetXLength(0.1 * s);
      c->SetYLength(0.1 * s);
      c->SetZLength(0.1 * s);
      all->AddInputData(posed(c, R, j.at, BodyPart::Joint, -1, kJointColor, fade));
      break;
    }
  }
  if (!j.grounded) return;
  // The anchor: a cone from below (world −z) whose tip touches the joint, or the carrier's
  // lower side where the joint is inside it.
  const double h = 0.15 * s;
  auto cone = vtkSmartPointer<vtkConeSource>::New();  // along its x axis, centred: tip at +h/2
  cone->SetHeight(h);
  cone->SetRadius(0.08 * s);
  cone->SetResolution(24);
  const Vec3 tip = j.at - 0.5 * inside * Vec3::UnitZ();
  all->AddInputData(posed(cone, frameAlong(Vec3::UnitZ(), 0), tip - 0.5 * h * Vec3::UnitZ(), BodyPart::Anchor, -1,
                          kAnchorColor, fade));
}

}  // namespace

vtkSmartPointer<vtkPolyData> bodiesPolyData(const BodySet& set, const VecX& q, double fade, bool triads) {
  auto all = vtkSmartPointer<vtkAppendPolyData>::New();
  const double s = set.scale();
  for (int b = 0; b < set.bodyCount(); ++b) {
    const BodyPose p = set.pose(q, b);
    Mat3 R = p.A;
    if (auto src = shapeSource(set.shapes()[static_cast<size_t>(b)], R))
      all->AddInputData(
          posed(src, R, p.r, BodyPart::Shape, b, kBodyColors[static_cast<size_t>(b) % kBodyColors.size()], fade));
    const double len = set.triadLength(b);
    for (int k = 0; k < 3 && triads; ++k) {
      auto arrow = vtkSmartPointer<vtkArrowSource>::New();  // from 0 to 1 along x
      arrow->SetTipResolution(16);
      arrow->SetShaftResolution(12);
      const Mat3 Rk = frameAlong(p.A.col(k), 0) * len;
      all->AddInputData(
          posed(arrow, Rk, p.r, static_cast<BodyPart>(1 + k), b, kTriadColors[static_cast<size_t>(k)], fade));
    }
  }
  const std::vector<JointMark> joints = set.joints(q);
  for (size_t j = 0; j < joints.size(); ++j) {
    // Inside the shape of a body it joins: the marker as long as that shape along the axis.
    double inside = 0;
    for (int b = 0; b < set.bodyCount(); ++b) {
      const BodyShape& sh = set.shapes()[static_cast<size_t>(b)];
      const BodyPose p = set.pose(q, b);
      if (sh.kind != BodyShape::Kind::None && (joints[j].at - p.r).norm() < 0.5 * sh.size.norm())
        inside = std::max(inside, extentAlong(sh, p.A, joints[j].axis));
    }
    addJoint(all, joints[j], s, inside, fade);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (all->GetNumberOfInputConnections(0) == 0) return out;
  all->Update();
  out->ShallowCopy(all->GetOutput());
  return out;
}

struct BodyMarks::Impl {
  BodySet set;
  vtkRenderer* renderer;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  bool visible = true;

  vtkActor* actor(size_t i) {
    while (actors.size() <= i) {
      auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      mapper->SetScalarModeToUseCellFieldData();
      mapper->SelectColorArray("rgb");
      mapper->SetColorModeToDirectScalars();
      mapper->ScalarVisibilityOn();
      mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
      auto a = vtkSmartPointer<vtkActor>::New();
      a->SetMapper(mapper);
      a->GetProperty()->SetSpecular(0.3);
      a->GetProperty()->SetSpecularPower(20);
      renderer->AddActor(a);
      actors.push_back(a);
    }
    return actors[i];
  }

  void show(const std::vector<const VecX*>& qs) {
    for (size_t i = 0; i < qs.size(); ++i) {
      // Older states fade towards white: the first of n by 0.8, the last not at all; the
      // triads are drawn on the last only.
      const double n = static_cast<double>(qs.size());
      const double fade = qs.size() > 1 ? 0.8 * (n - 1 - static_cast<double>(i)) / (n - 1) : 0;
      vtkActor* a = actor(i);
      auto* mapper = vtkPolyDataMapper::SafeDownCast(a->GetMapper());
      mapper->SetInputData(bodiesPolyData(set, *qs[i], fade, i + 1 == qs.size()));
      // Where an older state covers the same surface (a hub spinning in place), it lies behind.
      mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(0, 4 * (n - 1 - static_cast<double>(i)));
      a->SetVisibility(visible);
    }
    for (size_t i = qs.size(); i < actors.size(); ++i) actors[i]->SetVisibility(false);
    shown = qs.size();
  }
  size_t shown = 0;
};

BodyMarks::BodyMarks(BodySet set, vtkRenderer* renderer)
    : impl_(std::make_unique<Impl>(Impl{std::move(set), renderer, {}, true, 0})) {}
BodyMarks::~BodyMarks() {
  for (auto& a : impl_->actors) impl_->renderer->RemoveActor(a);
}
const BodySet& BodyMarks::set() const { return impl_->set; }
void BodyMarks::place(const VecX& q) {
  if (q.size() == 12 * impl_->set.bodyCount()) impl_->show({&q});
}
void BodyMarks::placeStrobe(const std::vector<VecX>& qs) {
  std::vector<const VecX*> ptrs;
  for (const VecX& q : qs)
    if (q.size() == 12 * impl_->set.bodyCount()) ptrs.push_back(&q);
  impl_->show(ptrs);
}
void BodyMarks::setVisible(bool on) {
  impl_->visible = on;
  for (size_t i = 0; i < impl_->actors.size(); ++i) impl_->actors[i]->SetVisibility(on && i < impl_->shown);
}

}  // namespace ancf::render
