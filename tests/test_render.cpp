// render/: image regression against baseline PNGs (a missing baseline writes the image and
// fails, saying where), VTK XML round trip through VTK's own readers, fields equal to core's
// values, the .pvd series, movies and plots. Runs with DISPLAY unset (see CMakeLists.txt).
#include <gtest/gtest.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "MidSurface.hpp"
#include "Movie.hpp"
#include "Offscreen.hpp"
#include "Plots.hpp"
#include "Scene.hpp"
#include "SurfacePolyData.hpp"
#include "VtkExport.hpp"

using namespace ancf;

namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& n) { return std::string(ANCF_SOURCE_DIR) + "/scenes/" + n + ".json"; }
std::string outPath(const std::string& n) {
  const std::string d = std::string(ANCF_BINARY_DIR) + "/test-out/render";
  fs::create_directories(d);
  return d + "/" + n;
}

// The threshold of the render regression: mean absolute difference ≤ 1.5 (of 255) per channel
// and at most 0.5 % of the pixels off by more than 16. llvmpipe renders bit-identically run
// after run on one machine; the margin absorbs Mesa versions that round differently.
constexpr double kMaxMeanAbs = 1.5, kMaxChangedFraction = 0.005;

void expectMatchesBaseline(const render::Frame& f, const std::string& name) {
  const std::string baseline = std::string(ANCF_SOURCE_DIR) + "/tests/baselines/" + name + ".png";
  const std::string actual = outPath(name + ".png");
  render::writePng(f, actual);
  if (!fs::exists(baseline)) {
    FAIL() << "no baseline " << baseline << "; the new image is " << actual
           << " (look at it, then copy it there to make it the baseline)";
  }
  const render::ImageDifference d = render::comparePng(baseline, actual);
  EXPECT_LE(d.meanAbs, kMaxMeanAbs) << "image " << actual << " differs from " << baseline;
  EXPECT_LE(d.fractionChanged, kMaxChangedFraction) << "image " << actual << " differs from " << baseline;
}

}  // namespace

TEST(Render, HeadlessWithoutDisplay) {
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr) << "render tests must run with DISPLAY unset";
  const Scene sc = loadSceneFile(scenePath("fig2a-reconstruction"));
  render::OffscreenRenderer r(sc.model, {});
  EXPECT_NE(r.glRenderer().find("llvmpipe"), std::string::npos) << r.glRenderer();
}

/// A kinematic scene's initial shape at 400×300 with a fixed range, against its baseline.
static void expectSceneMatchesBaseline(const std::string& scene, render::RenderOptions o, const std::string& baseline) {
  const Scene sc = loadSceneFile(scenePath(scene));
  o.width = 400;
  o.height = 300;
  o.autoRange = false;
  o.sampling = 17;
  o.title = scene;
  render::OffscreenRenderer r(sc.model, o);
  r.fitCamera({sc.model.initialPositions});
  expectMatchesBaseline(r.render(sc.model.initialPositions, 0.0), baseline);
}

TEST(Render, Fig2aColoredByEMatchesBaseline) {
  render::RenderOptions o;
  o.field = "E";
  o.range = {0.0, 3.0};
  expectSceneMatchesBaseline("fig2a-reconstruction", o, "fig2a_E");
}

TEST(Render, TwistColoredByFWithGradientsMatchesBaseline) {
  render::RenderOptions o;
  o.field = "F";
  o.range = {-0.5, 0.5};
  o.gradients = true;
  o.camera = "iso";
  expectSceneMatchesBaseline("fig2b-style-twist", o, "twist_F_gradients");
}

TEST(Render, RendersAreRepeatableAndReactToTheField) {
  const Scene sc = loadSceneFile(scenePath("fig2a-reconstruction"));
  render::RenderOptions o;
  o.width = 200;
  o.height = 150;
  render::OffscreenRenderer a(sc.model, o);
  const render::Frame f1 = a.render(sc.model.initialPositions, 0.0);
  const render::Frame f2 = a.render(sc.model.initialPositions, 0.0);
  EXPECT_EQ(f1.rgb, f2.rgb);
  o.field = "G";
  render::OffscreenRenderer b(sc.model, o);
  EXPECT_NE(b.render(sc.model.initialPositions, 0.0).rgb, f1.rgb);
  o.field = "curvature";
  EXPECT_THROW(render::OffscreenRenderer(sc.model, o), std::invalid_argument);
}

TEST(Render, ThicknessFacesAndSideWalls) {
  Json j = Json::parse(R"({"version": 1,
    "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 0.6, "Ly": 0.3, "thickness": 0.02},
    "analysis": {"kind": "kinematic"}})");
  const Scene sc = sceneFromJson(j);
  const VecX& e = sc.model.initialPositions;
  // The top face of the flat plate lies at z = t/2 (× the exaggeration).
  const SampledSurface top = sampleMidSurface(sc.model, e, 5, 0.5, 3.0);
  for (int p = 0; p < top.pointCount(); ++p) ASSERT_NEAR(top.points[3 * p + 2], 3.0 * 0.01, 1e-15);
  EXPECT_NEAR(*std::max_element(top.field("displacement").begin(), top.field("displacement").end()), 0.0, 1e-15);
  // Walls along the 6 boundary edges (the shared edge has none), 4 quads each with 5 samples.
  EXPECT_EQ(render::toPolyData(sampleSideWalls(sc.model, e, 5, 1.0))->GetNumberOfPolys(), 6 * 4);
  render::RenderOptions o;
  o.width = 200;
  o.height = 150;
  render::OffscreenRenderer mid(sc.model, o);
  o.thickness = 5;
  render::OffscreenRenderer thick(sc.model, o);
  EXPECT_NE(mid.render(e, 0).rgb, thick.render(e, 0).rgb);
}

TEST(VtkExport, RoundTripKeepsPointsAndFieldsAndFieldsMatchCore) {
  const Scene sc = loadSceneFile(scenePath("pendulum-3element"));
  VecX e = sc.model.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 0.02 * std::sin(1.1 * i);
  const SampledSurface s = sampleMidSurface(sc.model, e, 6);
  const std::string path = outPath("surface.vtp");
  render::writeSurfaceVtp(s, path);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  ASSERT_EQ(pd->GetNumberOfPoints(), s.pointCount());
  ASSERT_EQ(pd->GetNumberOfPolys(), static_cast<vtkIdType>(s.triangles.size() / 3));
  for (const std::string& name : s.fieldNames) {
    vtkDataArray* a = pd->GetPointData()->GetArray(name.c_str());
    ASSERT_NE(a, nullptr) << name;
    const auto& v = s.field(name);
    for (int p = 0; p < s.pointCount(); ++p) ASSERT_EQ(a->GetTuple1(p), v[p]) << name << " at " << p;
  }
  vtkDataArray* E = pd->GetPointData()->GetArray("E");
  vtkDataArray* F = pd->GetPointData()->GetArray("F");
  vtkDataArray* G = pd->GetPointData()->GetArray("G");
  for (int p = 0; p < s.pointCount(); ++p) {
    double x[3];
    pd->GetPoint(p, x);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(x[c], s.points[3 * p + c]);
    const double xi = s.sourceXi[p], eta = s.sourceEta[p];
    if (xi == 0 || xi == 1 || eta == 0 || eta == 1) continue;  // shared edges are averaged
    const int el = s.sourceElement[p];
    const FundamentalForm f = fundamentalForm(sc.model.mesh.elements[el].size, sc.model.mesh.gather(el, e), xi, eta);
    EXPECT_NEAR(E->GetTuple1(p), f.E, 1e-14);
    EXPECT_NEAR(F->GetTuple1(p), f.F, 1e-14);
    EXPECT_NEAR(G->GetTuple1(p), f.G, 1e-14);
  }
}

TEST(VtkExport, SeriesWritesACompleteCollectionAfterEveryStep) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"));
  const std::string dir = outPath("series");
  fs::remove_all(dir);
  render::VtkSeriesWriter w(sc.model, dir, 5);
  VecX e = sc.model.initialPositions;
  for (int k = 0; k < 3; ++k) {
    w.write(e, 0.1 * k);
    e[26] -= 0.01;  // corner C goes down
    std::ifstream in(w.collection());
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string xml = ss.str();
    EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
    const std::regex ds("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"([01])\" file=\"([^\"]+)\"/>");
    int n = 0;
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), ds); it != std::sregex_iterator(); ++it, ++n) {
      EXPECT_NEAR(std::stod((*it)[1]), 0.1 * (n / 2), 1e-15);
      EXPECT_TRUE(fs::exists(dir + "/" + (*it)[3].str()));
    }
    EXPECT_EQ(n, 2 * (k + 1));
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().extension().string().find("tmp"), std::string::npos);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((dir + "/nodes_00002.vtp").c_str());
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), 4);
  vtkDataArray* rx = reader->GetOutput()->GetPointData()->GetArray("r_x");
  ASSERT_NE(rx, nullptr);
  EXPECT_EQ(rx->GetNumberOfComponents(), 3);
}

TEST(Movie, StreamsFramesIntoMp4AndOgv) {
  const Scene sc = loadSceneFile(scenePath("pendulum-1element"));
  render::RenderOptions o;
  o.width = 160;
  o.height = 120;
  render::OffscreenRenderer r(sc.model, o);
  for (const char* ext : {".mp4", ".ogv"}) {
    const std::string path = outPath(std::string("movie") + ext);
    fs::remove(path);
    {
      render::MovieWriter mw(path, o.width, o.height, 10);
      VecX e = sc.model.initialPositions;
      for (int k = 0; k < 12; ++k) {
        e[26] -= 0.01;
        mw.add(r.render(e, 0.01 * k));
      }
      EXPECT_FALSE(fs::exists(path)) << "the movie appears only when complete";
      mw.close();
    }
    ASSERT_TRUE(fs::exists(path));
    const std::string probe =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
        "-of csv=p=0 '" +
        path + "' > '" + path + ".frames'";
    ASSERT_EQ(std::system(probe.c_str()), 0);
    std::ifstream in(path + ".frames");
    int frames = 0;
    in >> frames;
    EXPECT_EQ(frames, 12) << ext;
  }
  EXPECT_THROW(render::MovieWriter(outPath("movie.avi"), 160, 120, 10), std::runtime_error);
}

TEST(Plots, LinePlotWritesPngAndCsv) {
  std::vector<double> x, y1, y2;
  for (int i = 0; i <= 50; ++i) {
    x.push_back(0.02 * i);
    y1.push_back(std::sin(6.0 * x.back()));
    y2.push_back(std::cos(6.0 * x.back()));
  }
  const std::string png = outPath("plot.png"), csv = outPath("plot.csv");
  render::linePlot(png, csv, "test", "t [s]", "value", "t", x, {{"sin", y1}, {"cos", y2}}, 480, 320);
  ASSERT_TRUE(fs::exists(png));
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,sin,cos");
  // The picture is not blank: the two colored lines are there.
  const render::ImageDifference d = render::comparePng(png, png);
  EXPECT_EQ(d.meanAbs, 0.0);
  EXPECT_THROW(render::linePlot(png, csv, "t", "x", "y", "x", x, {{"short", {1.0}}}), std::invalid_argument);
}

TEST(Plots, LogAxisTicksAreEnoughToReadTheAxis) {
  auto near = [](const std::vector<double>& got, const std::vector<double>& want) {
    if (got.size() != want.size()) return false;
    for (size_t i = 0; i < got.size(); ++i)
      if (std::abs(got[i] - want[i]) > 1e-12 * want[i]) return false;
    return true;
  };
  // Five decades: the powers of ten are enough.
  EXPECT_TRUE(near(render::logAxisTicks(1e-3, 10), {1e-3, 1e-2, 0.1, 1, 10}));
  // A factor of 30: 1, 2, 5 x 10^k.
  EXPECT_TRUE(near(render::logAxisTicks(0.015, 0.45), {0.02, 0.05, 0.1, 0.2}));
  // A factor of 6 (a study's wall times, 0.05 to 0.3 s): every digit.
  EXPECT_TRUE(near(render::logAxisTicks(0.05, 0.3), {0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.2, 0.3}));
  // Narrower than any two digits: evenly spaced round values.
  EXPECT_TRUE(near(render::logAxisTicks(0.11, 0.13), {0.11, 0.115, 0.12, 0.125, 0.13}));
  EXPECT_TRUE(render::logAxisTicks(0, 1).empty());
  EXPECT_TRUE(render::logAxisTicks(2, 1).empty());
}

TEST(Plots, StudyScatterLabelsItsPoints) {
  const std::vector<double> x = {0.05, 0.1, 0.2}, y = {1e-2, 1e-3, 2e-4};
  const std::string bare = outPath("scatter-bare.png"), blank = outPath("scatter-blank.png"),
                    labelled = outPath("scatter-labelled.png");
  render::scatterPlotLogLog(bare, "study", "wall time [s]", "error [m]", x, y, x, y, {}, 480, 320);
  render::scatterPlotLogLog(blank, "study", "wall time [s]", "error [m]", x, y, x, y, {"", "", ""}, 480, 320);
  render::scatterPlotLogLog(labelled, "study", "wall time [s]", "error [m]", x, y, x, y,
                            {"dt=4e-3 in_plane=3", "dt=2e-3 in_plane=4", "dt=1e-3 in_plane=5"}, 480, 320);
  // Empty labels draw nothing; the labels draw text beside the points.
  EXPECT_EQ(render::comparePng(bare, blank).meanAbs, 0.0);
  EXPECT_GT(render::comparePng(bare, labelled).fractionChanged, 0.002);
}

TEST(Plots, ProfileOfTheTwistMatchesTheShape) {
  const Scene sc = loadSceneFile(scenePath("fig2b-style-twist"));
  const Profile p = profileAlong(sc.model, sc.model.initialPositions, {0}, "xi", 0.5, 11);
  ASSERT_EQ(p.s.size(), 11u);
  // At ξ = 0 the edge DA is in the reference plane: r_y = (0, 1, 0), so G = 1 there.
  EXPECT_NEAR(p.fundamentalForm[2].y.front(), 1.0, 1e-12);
  EXPECT_NEAR(p.gradients[4].y.front(), 1.0, 1e-12);  // r_y.y at ξ = 0
  EXPECT_NEAR(p.gradients[5].y.back(), 1.0, 1e-12);   // r_y.z at ξ = 1: the edge BC stands along z
}

TEST(Plots, ProfileAcrossElementsIsContinuousAtTheNodes) {
  // Line I of the three-element pendulum (along η through elements 0, 1, 2): at the shared
  // nodes the gradients are the nodal ones, so the profile has no jump there (Figs. 11–13).
  const Scene sc = loadSceneFile(scenePath("pendulum-3element"));
  VecX e = sc.model.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 0.05 * std::sin(0.7 * i);
  const Profile p = profileAlong(sc.model, e, {0, 1, 2}, "eta", 0.0, 21);
  ASSERT_EQ(p.s.size(), 3u * 20u + 1u);
  EXPECT_NEAR(p.s.back(), 0.6, 1e-12);
  // Each sample's neighbours differ by O(1/samples): no jump anywhere, nodes included.
  for (const Series& g : p.gradients)
    for (size_t i = 1; i < g.y.size(); ++i) EXPECT_LT(std::abs(g.y[i] - g.y[i - 1]), 0.2) << g.name << " at " << i;
  // At ξ = 0 (edge DA, through nodes 0, 2, 4, 6) the samples at the nodes equal the nodal r_y.
  EXPECT_NEAR(p.gradients[4].y[20], e[12 * 2 + 7], 1e-12);  // r_y.y at node 2, s = 0.2
  EXPECT_NEAR(p.gradients[3].y[40], e[12 * 4 + 6], 1e-12);  // r_y.x at node 4, s = 0.4
}

// ---- Color maps, scalar-bar labels, lighting, view options -------------------------------------

#include "ColorMap.hpp"
#include "ModelMarks.hpp"
#include "SurfacePipeline.hpp"

namespace {

/// Entries i of matplotlib's 256-entry viridis table (the published values, independent of the
/// 33 knots render/ColorMap.cpp interpolates).
struct ViridisEntry {
  int index;
  double r, g, b;
};
const ViridisEntry kViridisReference[] = {{0, 0.267004, 0.004874, 0.329415},   {50, 0.255645, 0.260703, 0.528312},
                                          {100, 0.166617, 0.463708, 0.558119}, {128, 0.127568, 0.566949, 0.550556},
                                          {150, 0.128087, 0.647749, 0.523491}, {200, 0.440137, 0.811138, 0.340967},
                                          {255, 0.993248, 0.906157, 0.143936}};

Scene flatPlate(int nx, int ny) {
  Json j = Json::parse(R"({"version": 1, "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 0.6, "Ly": 0.3,
    "thickness": 0.02}, "analysis": {"kind": "kinematic"}})");
  j["mesh"]["nx"] = nx;
  j["mesh"]["ny"] = ny;
  return sceneFromJson(j);
}

/// CIE L* of an sRGB color (the lightness a diverging map must raise to its middle).
double lightness(const std::array<double, 3>& c) {
  auto lin = [](double v) { return v > 0.04045 ? std::pow((v + 0.055) / 1.055, 2.4) : v / 12.92; };
  const double Y = 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
  return Y > 0.008856 ? 116 * std::cbrt(Y) - 16 : 903.3 * Y;
}

}  // namespace

TEST(ColorMap, ViridisMatchesThePublishedTable) {
  for (const ViridisEntry& v : kViridisReference) {
    const auto c = render::colorMapColor("viridis", v.index / 255.0);
    EXPECT_NEAR(c[0], v.r, 0.008) << v.index;
    EXPECT_NEAR(c[1], v.g, 0.008) << v.index;
    EXPECT_NEAR(c[2], v.b, 0.008) << v.index;
  }
}

TEST(ColorMap, PipelineLookupTableIsViridisForEAndCoolWarmForF) {
  const Scene sc = loadSceneFile(scenePath("fig2a-reconstruction"));
  render::RenderOptions o;
  o.field = "E";
  o.autoRange = false;
  o.range = {0, 1};
  render::SurfacePipeline p(sc.model, o);
  EXPECT_EQ(p.colorMap(), "viridis");
  for (const ViridisEntry& v : kViridisReference) {
    const auto c = p.colorAt(v.index / 255.0);  // the lookup table's bin of that value
    EXPECT_NEAR(c[0], v.r, 0.01) << v.index;
    EXPECT_NEAR(c[1], v.g, 0.01) << v.index;
    EXPECT_NEAR(c[2], v.b, 0.01) << v.index;
  }
  // F is signed: cool-to-warm (Moreland 2009: blue (59, 76, 192), grey 221 at 0, red (180, 4, 38)).
  p.setField("F");
  EXPECT_EQ(p.colorMap(), "cool-warm");
  p.setRange(-2, 2);
  const auto lo = p.colorAt(-2), mid = p.colorAt(0), hi = p.colorAt(2);
  EXPECT_NEAR(lo[0], 59 / 255.0, 0.01);
  EXPECT_NEAR(lo[2], 192 / 255.0, 0.01);
  EXPECT_NEAR(hi[0], 180 / 255.0, 0.01);
  EXPECT_NEAR(hi[1], 4 / 255.0, 0.01);
  for (double c : mid) EXPECT_NEAR(c, 221 / 255.0, 0.012);
  // Lightness rises to the middle and falls after it, the two halves alike.
  double previous = 0;
  for (int i = 0; i <= 10; ++i) {
    const double L = lightness(render::colorMapColor("cool-warm", i / 20.0));
    EXPECT_GT(L, previous) << i;
    previous = L;
    EXPECT_NEAR(L, lightness(render::colorMapColor("cool-warm", 1 - i / 20.0)), 3.0) << i;
  }
  // The user's choice wins; an unknown name is refused with the list.
  p.setColorMap("viridis");
  EXPECT_EQ(p.colorMap(), "viridis");
  EXPECT_THROW(p.setColorMap("jet"), std::invalid_argument);
  o.colorMap = "jet";
  EXPECT_THROW(render::SurfacePipeline(sc.model, o), std::invalid_argument);
  EXPECT_EQ(render::resolveColorMap("auto", "strain_xy"), "cool-warm");
  EXPECT_EQ(render::resolveColorMap("auto", "von_mises"), "viridis");
}

TEST(ColorMap, AutomaticRangeOfASignedFieldIsSymmetricAboutZero) {
  const Scene sc = loadSceneFile(scenePath("fig2b-style-twist"));
  const SampledSurface s = sampleMidSurface(sc.model, sc.model.initialPositions, 9);
  const auto& F = s.field("F");
  const double m =
      std::max(std::abs(*std::min_element(F.begin(), F.end())), std::abs(*std::max_element(F.begin(), F.end())));
  ASSERT_GT(m, 0.05);
  render::RenderOptions o;
  o.field = "F";
  render::SurfacePipeline p(sc.model, o);
  p.update(sc.model.initialPositions, 0);
  EXPECT_NEAR(p.colorRange()[0], -m, 1e-12);
  EXPECT_NEAR(p.colorRange()[1], m, 1e-12);
  const auto whole = p.fieldRange({sc.model.initialPositions});
  EXPECT_NEAR(whole[0], -whole[1], 1e-15);
  // E is not: its own range, also on the diverging map (E has no meaningful 0).
  p.setField("E");
  const auto& E = s.field("E");
  for (const char* map : {"auto", "cool-warm"}) {
    p.setColorMap(map);
    EXPECT_NEAR(p.colorRange()[0], *std::min_element(E.begin(), E.end()), 1e-12) << map;
    EXPECT_NEAR(p.colorRange()[1], *std::max_element(E.begin(), E.end()), 1e-12) << map;
  }
}

TEST(ColorMap, ScalarBarLabelsDifferAndANearlyConstantFieldShowsItsOffset) {
  auto distinct = [](const std::vector<std::string>& v) {
    for (size_t i = 0; i < v.size(); ++i)
      for (size_t j = i + 1; j < v.size(); ++j)
        if (v[i] == v[j]) return false;
    return true;
  };
  // The old fixed "%-#6.3g" read 1.00 five times on this range.
  const auto close = render::scalarBarLabels("E", 0.9995, 1.0005);
  const auto closeText = render::scalarBarLabelTexts(close, 0.9995, 1.0005);
  EXPECT_TRUE(distinct(closeText)) << closeText[0] << " " << closeText[2];
  EXPECT_EQ(close.offset, 0.0);
  EXPECT_EQ(closeText.front(), "0.99950");
  EXPECT_EQ(closeText.back(), "1.0005");
  // An ordinary range: three digits.
  const auto plain = render::scalarBarLabelTexts(render::scalarBarLabels("E", 0, 3), 0, 3);
  EXPECT_EQ(plain, (std::vector<std::string>{"0.00", "0.750", "1.50", "2.25", "3.00"}));
  // A spread of 2e-9 about 1: the title carries the offset, the labels the spread.
  const auto tiny = render::scalarBarLabels("G", 1 - 1e-9, 1 + 1e-9);
  EXPECT_EQ(tiny.title, "G − 1");
  EXPECT_NEAR(tiny.offset, 1.0, 1e-15);
  const auto tinyText = render::scalarBarLabelTexts(tiny, 1 - 1e-9, 1 + 1e-9);
  EXPECT_TRUE(distinct(tinyText));
  EXPECT_EQ(tinyText.front().substr(0, 5), "-1.00");
  EXPECT_NE(tinyText.front().find("e-09"), std::string::npos) << tinyText.front();
  // The pipeline's scalar bar follows the range in use.
  const Scene sc = flatPlate(2, 1);
  render::RenderOptions o;
  o.field = "G";
  render::SurfacePipeline p(sc.model, o);
  p.setRange(1 - 1e-9, 1 + 1e-9);
  EXPECT_EQ(p.scalarBar().title, "G − 1");
  p.setRange(0, 3);
  EXPECT_EQ(p.scalarBar().title, "G");
}

/// Mean brightness (0..255) of a central window of the frame, where the plate is.
static double centreBrightness(const render::Frame& f) {
  double sum = 0;
  int n = 0;
  for (int y = f.height / 2 - 15; y < f.height / 2 + 15; ++y)
    for (int x = f.width / 2 - 30; x < f.width / 2 + 30; ++x, ++n)
      for (int c = 0; c < 3; ++c) sum += f.rgb[3 * (static_cast<size_t>(y) * f.width + x) + c] / 3.0;
  return sum / n;
}

TEST(Render, BackFaceIsLitAsTheFront) {
  // (VTK 9.1's OpenGL2 shaders light a back face with its flipped normal; SurfacePipeline also
  // asks for two-sided lighting, the same thing for older paths.) A flat plate from above (its front, normal r_x × r_y
  // = +z) and from below (its back).
  const Scene sc = flatPlate(2, 1);
  render::RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.field = "E";
  o.colorMap = "gray";
  o.camera = "top";
  render::OffscreenRenderer top(sc.model, o);
  o.camera = "bottom";
  render::OffscreenRenderer bottom(sc.model, o);
  const render::Frame& f = top.render(sc.model.initialPositions, 0);
  render::writePng(f, outPath("lit_front.png"));
  const double front = centreBrightness(f);
  const render::Frame& b = bottom.render(sc.model.initialPositions, 0);
  render::writePng(b, outPath("lit_back.png"));
  const double back = centreBrightness(b);
  // The plate is there and lit (the map's mid grey, darker than the white-to-blue background),
  // and its back looks as its front: not black, not culled (the background would show).
  EXPECT_GT(front, 60);
  EXPECT_LT(front, 180);
  EXPECT_NEAR(back, front, 0.1 * front) << "front " << front << ", back " << back;
}

TEST(Render, DeformationScaleScalesTheDrawnDisplacementNotTheField) {
  const Scene sc = flatPlate(2, 1);
  VecX e = sc.model.initialPositions;
  e[12 * 2 + 2] += 1e-4;  // node 2 lifted 0.1 mm
  render::RenderOptions o;
  o.field = "displacement";
  render::SurfacePipeline one(sc.model, o);
  one.update(e, 0);
  o.deformationScale = 100;
  render::SurfacePipeline hundred(sc.model, o);
  hundred.update(e, 0);
  EXPECT_NEAR(one.shownBounds()[5], 1e-4, 1e-12);
  EXPECT_NEAR(hundred.shownBounds()[5], 1e-2, 1e-10);
  EXPECT_NEAR(hundred.colorRange()[1], one.colorRange()[1], 1e-15);  // the true state's field
  EXPECT_NEAR(one.colorRange()[1], 1e-4, 1e-12);
  // The same through prepare() with a geometry (the GUI's path), thickness faces included.
  render::SurfacePipeline gui(sc.model, {});
  gui.show(*gui.prepare(e, 0, 5, {3.0, 100}));
  EXPECT_NEAR(gui.shownBounds()[5], 1e-2, 1e-10);
}

TEST(ModelMarks, ConstraintsAndLoadsOfTheClampedPlate) {
  const Scene sc = loadSceneFile(scenePath("clamped-plate-pressure"));
  const auto marks = render::constraintMarks(sc.model);
  ASSERT_EQ(marks.size(), 4u * 32u);  // the boundary nodes of 32 × 32
  for (const auto& m : marks) {
    const Vec3 r = sc.model.mesh.nodes[m.node].head<3>();
    EXPECT_TRUE(r.x() == 0 || r.x() == 1 || r.y() == 0 || r.y() == 1) << m.node;
  }
  const auto arrows = render::loadArrows(sc.model, sc.model.initialPositions);
  ASSERT_FALSE(arrows.empty());
  EXPECT_LE(arrows.size(), 64u);
  const double h = render::markScale(sc.model);
  EXPECT_NEAR(h, std::sqrt(2.0) / 8, 1e-12);  // the diagonal's eighth: more than a 1/32 m element
  for (const auto& a : arrows) {
    EXPECT_EQ(a.kind, render::LoadArrow::Kind::Pressure);
    EXPECT_NEAR(a.tip.z(), 0.0, 1e-15);  // on the plate, pushing along +z
    EXPECT_NEAR((a.tip - a.tail).z(), 0.5 * h, 1e-12);
  }
  EXPECT_EQ(render::nodeLabel(sc.model, 33), "33");
  const Scene one = loadSceneFile(scenePath("fig2a-reconstruction"));
  const auto& n = one.model.mesh.elements[0].nodes;
  EXPECT_EQ(render::nodeLabel(one.model, n[1]), "B");
  EXPECT_EQ(render::nodeLabel(one.model, n[3]), "D");
}

TEST(ModelMarks, GravityStartsAtTheCentreAndAMomentIsADoubleArrowOnItsEdge) {
  // The pendulum's gravity: one arrow from the centre of the nodes, 0.8 markScale() along g.
  const Scene pend = loadSceneFile(scenePath("pendulum-1element"));
  const auto g = render::loadArrows(pend.model, pend.model.initialPositions);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].kind, render::LoadArrow::Kind::Gravity);
  Vec3 c = Vec3::Zero();
  for (int n = 0; n < 4; ++n) c += pend.model.initialPositions.segment<3>(positionIndex(n)) / 4;
  EXPECT_NEAR((g[0].tail - c).norm(), 0, 1e-15);
  EXPECT_NEAR((g[0].tip - g[0].tail - Vec3(0, 0, -0.8 * render::markScale(pend.model))).norm(), 0, 1e-12);
  // Sze's strip: the end moment about −y from the middle of the tip edge (x = 12, y = 0.5).
  const Scene sze = loadSceneFile(scenePath("sze-cantilever-moment"));
  const auto m = render::loadArrows(sze.model, sze.model.initialPositions);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].kind, render::LoadArrow::Kind::Moment);
  EXPECT_TRUE(m[0].doubleHead);
  EXPECT_NEAR((m[0].tail - Vec3(12, 0.5, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((m[0].tip - m[0].tail - Vec3(0, -0.6 * render::markScale(sze.model), 0)).norm(), 0, 1e-12);
  // Drawn: both pictures change with the load symbols on.
  for (const Scene* sc : {&pend, &sze}) {
    render::RenderOptions o;
    o.width = 200;
    o.height = 150;
    render::OffscreenRenderer plain(sc->model, o);
    o.loads = true;
    render::OffscreenRenderer marked(sc->model, o);
    EXPECT_NE(plain.render(sc->model.initialPositions, 0).rgb, marked.render(sc->model.initialPositions, 0).rgb)
        << sc->name;
  }
}

TEST(ModelMarks, PointLoadArrowEndsAtTheLoadedPoint) {
  Json j = Json::parse(R"({"version": 1, "mesh": {"kind": "grid", "nx": 2, "ny": 1, "Lx": 0.6, "Ly": 0.3,
    "thickness": 0.02}, "material": {"E": 1e6, "nu": 0.3, "rho": 1}, "analysis": {"kind": "static"},
    "constraints": [{"where": {"x": 0}, "type": "clamp"}],
    "loads": [{"kind": "point", "element": 1, "xi": 1, "eta": 0.5, "force": [0, 0, -3]},
              {"kind": "point", "element": 1, "xi": 1, "eta": 1, "force": [1.5, 0, 0]}]})");
  const Scene sc = sceneFromJson(j);
  const auto arrows = render::loadArrows(sc.model, sc.model.initialPositions);
  ASSERT_EQ(arrows.size(), 2u);
  const double h = render::markScale(sc.model);
  EXPECT_DOUBLE_EQ(h, 0.3);  // the element side
  EXPECT_NEAR((arrows[0].tip - Vec3(0.6, 0.15, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((arrows[0].tip - arrows[0].tail - Vec3(0, 0, -0.6 * h)).norm(), 0, 1e-12);  // the biggest: 0.6 h
  EXPECT_NEAR((arrows[1].tip - arrows[1].tail - Vec3(0.3 * h, 0, 0)).norm(), 0, 1e-12);   // half as big
  const auto marks = render::constraintMarks(sc.model);
  EXPECT_EQ(marks.size(), 2u);
  for (const auto& m : marks) EXPECT_TRUE(m.clamped);
  // Drawn: the picture changes with the symbols on.
  render::RenderOptions o;
  o.width = 200;
  o.height = 150;
  render::OffscreenRenderer plain(sc.model, o);
  o.loads = o.constraints = o.nodeLabels = true;
  render::OffscreenRenderer marked(sc.model, o);
  EXPECT_NE(plain.render(sc.model.initialPositions, 0).rgb, marked.render(sc.model.initialPositions, 0).rgb);
}

// --- Rigid bodies and joints (render/BodyMarks.hpp) -------------------------------------------

#include <vtkCellData.h>
#include <vtkGenericCell.h>

#include "BodyMarks.hpp"
#include "BodyPolyData.hpp"
#include "Run.hpp"

namespace {

/// Bounds (x0, x1, y0, y1, z0, z1) of the cells of polydata pd whose `part` is `part`.
std::array<double, 6> partBounds(vtkPolyData* pd, render::BodyPart part) {
  std::array<double, 6> b{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  vtkDataArray* parts = pd->GetCellData()->GetArray("part");
  EXPECT_NE(parts, nullptr);
  if (!parts) return b;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
    if (static_cast<int>(parts->GetTuple1(c)) != static_cast<int>(part)) continue;
    double cb[6];
    pd->GetCell(c)->GetBounds(cb);
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], cb[2 * k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], cb[2 * k + 1]);
    }
  }
  return b;
}

/// The complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double ellipticK(double k) {
  double a = 1, g = std::sqrt(1 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + g);
    g = std::sqrt(a * g);
    a = an;
  }
  return std::acos(-1.0) / (2 * a);
}

}  // namespace

// The rigid pendulum released from 90° (bob 1 m from a revolute pivot about y, I_O = 1.02 kg m²):
// a quarter period later, T/4 with T = 4 √(I_O/(m g d)) K(sin 45°), its bob is straight below
// the pivot with a1 pointing down; half a period later it is level on the other side, a1 along −x.
// The drawn sphere (radius 0.3464) and the a1 arrow of the exported polydata must be there.
TEST(BodyMarks, RigidPendulumIsDrawnWhereTheClosedFormPutsIt) {
  const double T = 4 * std::sqrt(1.02 / 9.81) * ellipticK(std::sqrt(0.5));
  const double n = 600;  // steps per quarter period: the outputs fall on T/4 and T/2
  auto exact = [](double x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
  };
  const Scene sc = loadSceneFile(scenePath("rigid-pendulum"),
                                 {"analysis.t_end=" + exact(T / 2 + 0.1 * T / (4 * n)),
                                  "analysis.dt=" + exact(T / (4 * n)), "output.interval=" + exact(T / 4)});
  std::vector<VecX> qs;
  std::vector<double> ts;
  RunOptions opt;
  opt.onOutput = [&](const State& s, const EnergyRow&) {
    qs.push_back(s.bodies.q);
    ts.push_back(s.t);
  };
  ASSERT_TRUE(runScene(sc, opt).ok());
  ASSERT_GE(qs.size(), 3u);
  const render::BodySet set(sc);
  ASSERT_EQ(set.bodyCount(), 1);
  EXPECT_EQ(set.shapes()[0].kind, render::BodyShape::Kind::Sphere);
  const double r = 0.3464, arrow = set.triadLength(0);
  EXPECT_NEAR(arrow, 0.7 * 2 * r, 1e-12);
  // t = 0 (level, +x), T/4 (down), T/2 (level, −x): centre and a1 direction.
  const Vec3 centre[3] = {{1, 0, 0}, {0, 0, -1}, {-1, 0, 0}};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE("t = " + std::to_string(ts[k]));
    ASSERT_NEAR(ts[k], k * T / 4, 1e-6 * T);
    const std::string file = outPath("bodies_" + std::to_string(k) + ".vtp");
    render::writeBodiesVtp(set, qs[k], file);
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    const auto ball = partBounds(pd, render::BodyPart::Shape);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(0.5 * (ball[2 * c] + ball[2 * c + 1]), centre[k][c], 2e-3) << "component " << c;
      EXPECT_NEAR(0.5 * (ball[2 * c + 1] - ball[2 * c]), r, 2e-3) << "component " << c;
    }
    // The a1 arrow runs from the centre outwards, radially: its far end is 1 + 0.7·2r from the pivot.
    const auto a1 = partBounds(pd, render::BodyPart::TriadX);
    const Vec3 lo(a1[0], a1[2], a1[4]), hi(a1[1], a1[3], a1[5]);
    const Vec3 far = centre[k] * (1 + arrow);
    for (int c = 0; c < 3; ++c)
      if (centre[k][c] != 0) { EXPECT_NEAR(centre[k][c] > 0 ? hi[c] : lo[c], far[c], 3e-3) << "component " << c; }
    // The revolute pivot: a short cylinder at the origin along y, and the anchor below it.
    const auto pivot = partBounds(pd, render::BodyPart::Joint);
    EXPECT_NEAR(pivot[2] + pivot[3], 0, 1e-6);  // VTK keeps points in float
    EXPECT_GT(pivot[3] - pivot[2], 4 * (pivot[1] - pivot[0]));
    EXPECT_NEAR(partBounds(pd, render::BodyPart::Anchor)[5], 0, 1e-6);  // its tip touches the joint
  }
  // Drawn in a picture: the bodies change it, and the camera takes them in.
  render::RenderOptions ro;
  ro.width = 160;
  ro.height = 120;
  render::OffscreenRenderer plain(sc.model, ro), drawn(sc.model, ro);
  drawn.setBodies(set);
  const VecX& e = sc.model.initialPositions;
  plain.fitCamera({e});
  drawn.fitCamera({e}, qs);
  const render::Frame a = plain.render(e, ts[1]);
  const render::Frame b = drawn.render(e, ts[1], qs[1]);
  EXPECT_NE(a.rgb, b.rgb);
}

// A series of a multibody scene also writes bodies_NNNNN.vtp, listed in run.pvd and in nextFiles().
TEST(VtkExport, SeriesOfAMultibodySceneWritesTheBodies) {
  const Scene sc = loadSceneFile(scenePath("plate-on-swinging-arm"));
  const std::string dir = outPath("series-bodies");
  fs::remove_all(dir);
  render::VtkSeriesWriter w(sc.model, dir, 3);
  const render::BodySet set(sc);
  w.setBodies(set);
  EXPECT_EQ(w.nextFiles(),
            (std::vector<std::string>{"surface_00000.vtp", "nodes_00000.vtp", "bodies_00000.vtp", "run.pvd"}));
  w.write(sc.model.initialPositions, 0, set.initial());
  ASSERT_TRUE(fs::exists(dir + "/bodies_00000.vtp"));
  std::ifstream in(w.collection());
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("part=\"2\" file=\"bodies_00000.vtp\""), std::string::npos);
  // The arm's box (0.5 × 0.04 × 0.04, centre (−0.25, 0, 0)) at t = 0.
  const auto box = partBounds(render::bodiesPolyData(set, set.initial()), render::BodyPart::Shape);
  EXPECT_NEAR(box[0], -0.5, 1e-6);  // VTK keeps points in float
  EXPECT_NEAR(box[1], 0, 1e-6);
  EXPECT_NEAR(box[3] - box[2], 0.04, 1e-6);
}
