#include "RenderCommands.hpp"

#include "CameraPresets.hpp"
#include "ColorMap.hpp"

#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <tuple>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <array>

#include "ArgParse.hpp"
#include "Cli.hpp"
#include "Movie.hpp"
#include "Options.hpp"
#include "Offscreen.hpp"
#include "Plots.hpp"
#include "ProgressLine.hpp"
#include "ProgressObserver.hpp"
#include "Scene.hpp"
#include "VtkExport.hpp"

namespace ancf::cli {

namespace {

/// The renderer's limits (render::kImageSideMin, kImageSideMax), said before the run instead of after it.
std::string sizeRange() {
  return std::to_string(render::kImageSideMin) + " to " + std::to_string(render::kImageSideMax);
}

bool parseSize(const std::string& s, int& w, int& h) {
  const size_t x = s.find('x');
  return x != std::string::npos && parseInt(s.substr(0, x), render::kImageSideMin, render::kImageSideMax, w) &&
         parseInt(s.substr(x + 1), render::kImageSideMin, render::kImageSideMax, h);
}

/// The solver in a worker thread publishes each output step into a bounded queue (it holds the
/// lock only to push); this thread renders and encodes them as they come.
int streamMovie(const Scene& sc, const render::RenderOptions& ro, const std::array<double, 6>& view,
                const std::string& movie, double fps, const std::string& outDir, std::ostream& out, std::ostream& err) {
  render::OffscreenRenderer r(sc.model, ro);
  r.setBodies(render::BodySet(sc));
  r.fitCamera(view);
  r.setRange(ro.range[0], ro.range[1]);
  render::MovieWriter mw(movie, ro.width, ro.height, fps);
  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::tuple<VecX, double, VecX>> queue;  // e, t, the bodies' q
  bool done = false, abort = false;
  std::exception_ptr solverError;
  RunSummary sum;
  std::thread solver([&] {
    try {
      RunOptions opt;
      opt.outDir = outDir;
      opt.onOutput = [&](const State& s, const EnergyRow&) {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return queue.size() < 8 || abort; });
        if (abort) throw std::runtime_error("rendering stopped");
        queue.emplace_back(s.e, s.t, s.bodies.q);
        cv.notify_all();
      };
      sum = runScene(sc, opt);
    } catch (...) { solverError = std::current_exception(); }
    std::lock_guard<std::mutex> lock(mu);
    done = true;
    cv.notify_all();
  });
  ProgressLine progress;
  try {
    for (;;) {
      std::tuple<VecX, double, VecX> item;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return !queue.empty() || done; });
        if (queue.empty()) break;
        item = std::move(queue.front());
        queue.pop_front();
        cv.notify_all();
      }
      const auto& [e, t, q] = item;
      mw.add(r.render(e, t, q));
      progress.show("render: frame " + std::to_string(mw.frames()) + ", t = " + std::to_string(t) + " s");
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mu);
      abort = true;
      cv.notify_all();
    }
    solver.join();
    throw;
  }
  solver.join();
  progress.done();
  if (solverError) std::rethrow_exception(solverError);
  if (!sum.ok()) err << "ancf render: the analysis failed: " << sum.message << "\n";
  mw.close();
  out << "wrote " << movie << " (" << mw.frames() << " frames at " << fps << " fps, " << ro.width << "x" << ro.height
      << ", field " << ro.field << ", streamed, " << std::filesystem::file_size(movie) << " bytes)\n";
  return sum.ok() ? Ok : AnalysisFailed;
}

}  // namespace

namespace {

/// The names joined by ", ", the default marked "(default)" (or with its own text).
std::string nameList(const std::vector<std::string>& names, const std::string& fallback,
                     const std::string& mark = "(default)") {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n + (n == fallback ? " " + mark : "");
  return s;
}

}  // namespace

const CommandSpec& renderSpec() {
  const render::RenderOptions defaults;
  static const CommandSpec spec{
      "ancf render",
      "scene",
      "render headless (OSMesa): one PNG, a strobe picture, or a movie",
      {{"--png", "FILE", "One picture: the state at --time (default: the last output).", Use::OneOf},
       {"--movie", "FILE", "Every output step as a frame, streamed to ffmpeg (FILE.mp4: libx264, FILE.ogv: libtheora).",
        Use::OneOf},
       {"--size", "WxH", "Image size, " + sizeRange() + " each (default 1280x720)."},
       {"--field", "NAME", "The field the surface is colored by: " + nameList(surfaceFieldNames(), defaults.field) + "."},
       {"--range", "LO,HI",
        "Fixed color range (default: the field's range over the whole run, symmetric about 0 for a signed field on a "
        "diverging map)."},
       {"--colormap", "NAME",
        "auto (default: viridis, or cool-warm for a signed field: F, the dot products, the strains), " +
            nameList(render::colorMapNames(), "") + "."},
       {"--camera", "NAME",
        render::cameraPresetList() + " (default " + std::string(render::kCameraPresets[0].name) +
            "); fitted to the whole run."},
       {"--view", "X0,X1,Y0,Y1,Z0,Z1", "Fit the camera to this box [m] instead."},
       {"--fps", "N", "Movie frame rate (default 30)."},
       {"--time", "T", "For --png: the output step nearest to T [s]."},
       {"--strobe", "N",
        "For --png: N configurations evenly spaced over the run, overlaid in one picture (the paper's \"motion "
        "simulation\" figures); a multibody scene's bodies and joints in each, the older ones faded."},
       {"--sampling", "N", "Samples per element edge (default: output.sampling of the scene)."},
       {"--zeta", "Z",
        "Thickness coordinate of the strain and von Mises fields, -0.5..0.5 (default: output.zeta of the scene, 0 = "
        "mid-surface)."},
       {"--no-edges", "", "Hide element boundaries."},
       {"--gradients", "", "Show r_x, r_y, r_z arrows."},
       {"--thickness", "S",
        "Draw the top and bottom faces and the side walls, the thickness exaggerated S times (1: true), instead of the "
        "mid-surface."},
       {"--deformation-scale", "S",
        "Draw e0 + S (e - e0): a small deflection made visible (the fields are those of the true state)."},
       {"--labels", "", "Node labels (A-D for one element, node ids otherwise)."},
       {"--constraints", "", "A symbol at each constrained node (cube: clamped, sphere: a joint)."},
       {"--loads", "", "Point and line loads as arrows, pressure as arrows on the normal."},
       {"--out", "DIR", "Also write points.csv, energy.csv, summary.json there (as `ancf run --out`)."},
       {"--set", "key=value", "Override a scene value by its JSON path (as for run); repeatable.", Use::Repeatable}},
      "Runs the scene and renders its deformed mid-surface headless (OSMesa; no X server, DISPLAY may be unset), "
      "colored by a field with a scalar bar and an annotation (scene, time, field); in a multibody scene also its "
      "rigid bodies (their shapes and frame triads) and joints.",
      "With --range and --view a movie streams: the solver runs in a worker thread and each output step is rendered "
      "and "
      "encoded as it comes (at most 8 steps wait). Without them the analysis runs first, keeping the coordinates of "
      "each output step (not frames), so that the camera and the color range fitted to the whole run hold still; the "
      "frames are then rendered one at a time and streamed to the encoder. Exit 3 when the analysis failed: the frames "
      "up to the failure are still rendered."};
  return spec;
}

namespace {

/// What `ancf render` was asked for, read from its options.
struct RenderArgs {
  std::string scenePath, png, movie, outDir;
  std::vector<std::string> sets;
  render::RenderOptions ro;
  double fps = 30, time = -1;
  int strobe = 0;
  bool fixedRange = false, haveView = false;
  std::array<double, 6> view{};
  int sampling = 0;
  double zeta = 2;  // unset
};

/// Reads and checks the options (each bad value says what it expects); false after a message.
bool parseRenderArgs(const std::vector<std::string>& a, RenderArgs& r, std::ostream& err) {
  ParsedArgs p;
  if (!parseArgs(renderSpec(), a, 1, p, err)) return false;
  render::RenderOptions& ro = r.ro;
  auto bad = [&](const std::string& sentence) { return err << "ancf render: " << sentence << "\n", false; };
  r.scenePath = p.positionals.empty() ? "" : p.positionals[0];
  r.png = p.value("--png");
  r.movie = p.value("--movie");
  r.outDir = p.value("--out");
  r.sets = p.all("--set");
  ro.field = p.value("--field", ro.field);
  ro.camera = p.value("--camera", ro.camera);
  ro.colorMap = p.value("--colormap", ro.colorMap);
  if (p.has("--no-edges")) ro.edges = false;
  if (p.has("--gradients")) ro.gradients = true;
  if (p.has("--labels")) ro.nodeLabels = true;
  if (p.has("--constraints")) ro.constraints = true;
  if (p.has("--loads")) ro.loads = true;
  if (p.has("--deformation-scale") && (!parseNumber(p.value("--deformation-scale"), ro.deformationScale) ||
                                       !(ro.deformationScale > 0 && ro.deformationScale <= 1e6)))
    return bad("--deformation-scale expects a factor in (0, 1e6]");
  if (p.has("--thickness") &&
      (!parseNumber(p.value("--thickness"), ro.thickness) || !(ro.thickness > 0 && ro.thickness <= 1000)))
    return bad("--thickness expects a factor in (0, 1000]");
  if (p.has("--size") && !parseSize(p.value("--size"), ro.width, ro.height))
    return bad("--size expects WxH, " + sizeRange() + " each, e.g. 1280x720");
  if (p.has("--range")) {
    std::vector<double> v;
    if (!parseNumbers(p.value("--range"), ',', 2, v) || !(v[1] > v[0]))
      return bad("--range expects LO,HI with LO < HI");
    ro.range = {v[0], v[1]};
    r.fixedRange = true;
    ro.autoRange = false;
  }
  if (p.has("--view")) {
    std::vector<double> b;
    const bool ok = parseNumbers(p.value("--view"), ',', 6, b);
    if (ok) std::copy(b.begin(), b.end(), r.view.begin());
    if (!ok || !(r.view[1] >= r.view[0] && r.view[3] >= r.view[2] && r.view[5] >= r.view[4]))
      return bad("--view expects X0,X1,Y0,Y1,Z0,Z1 with X0 <= X1, Y0 <= Y1, Z0 <= Z1");
    r.haveView = true;
  }
  if (p.has("--fps") && (!parseNumber(p.value("--fps"), r.fps) || !(r.fps > 0 && r.fps <= 240)))
    return bad("--fps expects a number in (0, 240]");
  if (p.has("--time") && (!parseNumber(p.value("--time"), r.time) || r.time < 0))
    return bad("--time expects a time >= 0 [s]");
  if (p.has("--strobe") && !parseInt(p.value("--strobe"), 2, 60, r.strobe))
    return bad("--strobe expects 2 to 60 configurations");
  if (p.has("--zeta") && (!parseNumber(p.value("--zeta"), r.zeta) || !(r.zeta >= -0.5 && r.zeta <= 0.5)))
    return bad("--zeta expects a number in [-0.5, 0.5]");
  if (p.has("--sampling") && !parseInt(p.value("--sampling"), 2, 64, r.sampling))
    return bad("--sampling expects 2 to 64");
  if (r.scenePath.empty() || (r.png.empty() == r.movie.empty()))
    return bad("give a scene and one of --png FILE or --movie FILE (see 'ancf render --help')");
  if (r.strobe && r.png.empty()) return bad("--strobe draws one picture: use it with --png");
  if (!r.movie.empty()) {  // said before the run, as a usage error (issue 23, item 17)
    const std::string ext = std::filesystem::path(r.movie).extension().string();
    if (ext != ".mp4" && ext != ".ogv")
      return err << "ancf render: --movie writes FILE.mp4 or FILE.ogv, not \"" << ext << "\"\n", false;
    if (ro.width % 2 || ro.height % 2) return bad("--movie needs an even --size width and height");
  }
  if (!render::findCameraPreset(ro.camera))
    return err << "ancf render: --camera is " << render::cameraPresetList(" or ") << ", not \"" << ro.camera << "\"\n",
           false;
  try {
    render::checkColorMap(ro.colorMap);
  } catch (const std::invalid_argument& x) { return err << "ancf render: --colormap: " << x.what() << "\n", false; }
  return true;
}

/// Pass 2 of a render that is not streamed: the frames of the kept output steps.
/// bodies: the bodies' coordinates q of each kept step (empty vectors in a scene without bodies).
void renderFrames(const Scene& sc, const RenderArgs& ra, const std::vector<VecX>& states,
                  const std::vector<double>& times, const std::vector<VecX>& bodies, std::ostream& out) {
  const render::RenderOptions& ro = ra.ro;
  render::OffscreenRenderer r(sc.model, ro);
  r.setBodies(render::BodySet(sc));
  r.fitCamera(states, bodies);
  if (!ra.fixedRange) {
    const auto range = r.fieldRange(states);
    r.setRange(range[0], range[1]);
  }
  if (!ra.png.empty() && ra.strobe) {
    // Configurations evenly spaced over the output steps, first and last included.
    std::vector<VecX> shown, shownBodies;
    std::vector<double> at;
    const size_t n = std::min<size_t>(static_cast<size_t>(ra.strobe), states.size());
    for (size_t k = 0; k < n; ++k) {
      const size_t i = n == 1 ? 0 : (k * (states.size() - 1) + (n - 1) / 2) / (n - 1);
      shown.push_back(states[i]);
      shownBodies.push_back(bodies[i]);
      at.push_back(times[i]);
    }
    render::writePng(r.renderStrobe(shown, at, shownBodies), ra.png);
    out << "wrote " << ra.png << " (" << n << " configurations from t = " << at.front() << " to " << at.back() << " s, "
        << ro.width << "x" << ro.height << ", field " << ro.field << ")\n";
  } else if (!ra.png.empty()) {
    size_t k = states.size() - 1;
    if (ra.time >= 0)
      for (size_t i = 0; i < times.size(); ++i)
        if (std::abs(times[i] - ra.time) < std::abs(times[k] - ra.time)) k = i;
    render::writePng(r.render(states[k], times[k], bodies[k]), ra.png);
    out << "wrote " << ra.png << " (t = " << times[k] << " s, " << ro.width << "x" << ro.height << ", field "
        << ro.field << ")\n";
  } else {
    render::MovieWriter mw(ra.movie, ro.width, ro.height, ra.fps);
    ProgressLine progress;
    for (size_t i = 0; i < states.size(); ++i) {
      mw.add(r.render(states[i], times[i], bodies[i]));
      progress.show("render: frame " + std::to_string(i + 1) + " of " + std::to_string(states.size()));
    }
    progress.done();
    mw.close();
    out << "wrote " << ra.movie << " (" << mw.frames() << " frames at " << ra.fps << " fps, " << ro.width << "x"
        << ro.height << ", field " << ro.field << ", " << std::filesystem::file_size(ra.movie) << " bytes)\n";
  }
}

}  // namespace

int renderCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  RenderArgs ra;
  if (!parseRenderArgs(a, ra, err)) return Usage;
  refuseOverwritingInputs(ra.png.empty() ? ra.movie : ra.png, {{"scene", ra.scenePath}});
  const Scene sc = loadSceneFile(ra.scenePath, ra.sets);
  ra.ro.sampling = ra.sampling ? ra.sampling : sc.output.sampling;
  ra.ro.zeta = ra.zeta <= 0.5 ? ra.zeta : sc.output.zeta;
  ra.ro.title = sc.name.empty() ? std::filesystem::path(ra.scenePath).stem().string() : sc.name;

  if (!ra.movie.empty() && ra.fixedRange && ra.haveView)
    return streamMovie(sc, ra.ro, ra.view, ra.movie, ra.fps, ra.outDir, out, err);

  // Pass 1: the analysis, keeping the coordinates of each output step.
  std::vector<VecX> states, bodies;
  std::vector<double> times;
  RunOptions opt;
  opt.outDir = ra.outDir;
  ProgressObserver runProgress;
  opt.observers.push_back(&runProgress);
  opt.onOutput = [&](const State& s, const EnergyRow&) {
    states.push_back(s.e);
    bodies.push_back(s.bodies.q);
    times.push_back(s.t);
  };
  const RunSummary sum = runScene(sc, opt);
  if (!sum.ok()) err << "ancf render: the analysis failed: " << sum.message << "\n";
  if (states.empty()) return AnalysisFailed;
  renderFrames(sc, ra, states, times, bodies, out);  // pass 2
  return sum.ok() ? Ok : AnalysisFailed;
}

namespace {

/// What --plots draws, gathered at each output step.
struct PlotData {
  std::vector<double> t;
  std::vector<std::vector<double>> pts;  ///< x, y, z of each tracked point
  std::vector<render::Series> energy = {{"kinetic", {}},       {"strain", {}},          {"gravity", {}},
                                        {"external_work", {}}, {"constraint_work", {}}, {"dissipated", {}},
                                        {"total", {}}};
  VecX profileState;
  double profileTime = -1;
};

/// The plots of a run into DIR/plots, each file named in the folder's manifest before it is made.
void writeRunPlots(const Scene& sc, const PlotData& d, OutputFolder& folder, std::ostream& err) {
  const std::string dir = folder.dir() + "/plots";
  std::filesystem::create_directories(dir);
  auto file = [&](const std::string& name) {
    folder.add("plots/" + name);
    return dir + "/" + name;
  };
  auto png = [&](const std::string& stem) { return file(stem + ".png"); };
  auto csv = [&](const std::string& stem) { return file(stem + ".csv"); };
  const std::vector<double>& t = d.t;
  const ProfileSettings& pf = sc.output.profile;
  const std::string title = sc.name.empty() ? sc.source : sc.name;
  const std::string xName = sc.analysis.kind == AnalysisSettings::Kind::Static ? "load_factor" : "t";
  const std::string xLabel = xName == "t" ? "t [s]" : "load factor";
  // Curves against time need two rows at least (a kinematic run has one: no time plots).
  for (size_t k = 0; k < sc.output.points.size() && t.size() >= 2; ++k) {
    const std::string& n = sc.output.points[k].name;
    render::linePlot(png("point_" + n), csv("point_" + n), title + ": point " + n, xLabel, "position [m]", xName, t,
                     {{n + "_x", d.pts[3 * k]}, {n + "_y", d.pts[3 * k + 1]}, {n + "_z", d.pts[3 * k + 2]}});
  }
  if (t.size() >= 2)
    render::linePlot(png("energy"), csv("energy"), title + ": energy", xLabel, "energy [J]", xName, t, d.energy);
  if (pf.enabled && d.profileState.size()) {
    const Profile p = profileAlong(sc.model, d.profileState, pf.elements, pf.along, pf.at, 51);
    std::ostringstream where;
    where << " along " << pf.along << " (" << (pf.along == "xi" ? "eta" : "xi") << " = " << pf.at << "), elements";
    for (int el : pf.elements) where << " " << el;
    where << ", t = " << d.profileTime << " s";
    render::linePlot(png("profile_gradients"), csv("profile_gradients"), "gradient components" + where.str(), "s [m]",
                     "component", "s", p.s, p.gradients);
    render::linePlot(png("profile_norms_dots"), csv("profile_norms_dots"), "norms and dot products" + where.str(),
                     "s [m]", "value", "s", p.s, p.normsAndDots);
    render::linePlot(png("profile_fundamental_form"), csv("profile_fundamental_form"), "E, F, G" + where.str(), "s [m]",
                     "value", "s", p.s, p.fundamentalForm);
    // The paper's split: norms (Fig. 3), dot products (Fig. 4), and each gradient's components
    // (Figs. 11–13).
    const std::vector<Series> norms(p.normsAndDots.begin(), p.normsAndDots.begin() + 3);
    const std::vector<Series> dots(p.normsAndDots.begin() + 3, p.normsAndDots.end());
    render::linePlot(png("profile_norms"), csv("profile_norms"), "norms of r_x, r_y, r_z" + where.str(), "s [m]",
                     "norm", "s", p.s, norms);
    render::linePlot(png("profile_dots"), csv("profile_dots"), "dot products" + where.str(), "s [m]", "dot product",
                     "s", p.s, dots);
    const char* vectors[3] = {"rx", "ry", "rz"};
    for (int q = 0; q < 3; ++q) {
      const std::vector<Series> comps(p.gradients.begin() + 3 * q, p.gradients.begin() + 3 * q + 3);
      render::linePlot(png(std::string("profile_") + vectors[q]), csv(std::string("profile_") + vectors[q]),
                       std::string("components of r_") + vectors[q][1] + where.str(), "s [m]", "component", "s", p.s,
                       comps);
    }
  }
  err << "plots in " << dir << "\n";
}

bool sameFolder(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace

RunSummary runWithExtras(const Scene& sc, const RunOptions& base, const RunExtras& extras, std::ostream& err,
                         const Checkpoint* from) {
  RunOptions opt = base;
  const std::string what = "scene " + (sc.name.empty() ? sc.source : sc.name);
  const std::vector<CommandInput> inputs = {{"scene", sc.source}};
  // The folders, claimed before anything is written: --out (plots/ in it), and --vtk (its own
  // folder, or the same one).
  const bool shared = !base.outDir.empty() && !extras.vtkDir.empty() && sameFolder(base.outDir, extras.vtkDir);
  std::vector<std::string> kinds = kRunFileKinds;
  if (shared) kinds.insert(kinds.end(), kVtkSeriesFileKinds.begin(), kVtkSeriesFileKinds.end());
  std::unique_ptr<OutputFolder> outFolder, vtkFolder;
  if (!base.outDir.empty() && !base.folder)
    outFolder = from ? OutputFolder::resume(base.outDir, what, from->run)
                     : std::make_unique<OutputFolder>(base.outDir, what, kinds, inputs);
  if (outFolder) opt.folder = outFolder.get();
  if (!extras.vtkDir.empty() && !shared)
    vtkFolder = std::make_unique<OutputFolder>(extras.vtkDir, what + " (VTK series)", kVtkSeriesFileKinds, inputs);
  OutputFolder* vtkInto = shared ? opt.folder : vtkFolder.get();
  std::unique_ptr<render::VtkSeriesWriter> vtk;
  if (!extras.vtkDir.empty()) {
    vtk = std::make_unique<render::VtkSeriesWriter>(sc.model, extras.vtkDir, sc.output.sampling, sc.output.zeta);
    vtk->setBodies(render::BodySet(sc));  // bodies_NNNNN.vtp in a multibody scene
  }
  PlotData d;
  d.pts.resize(3 * sc.output.points.size());
  const ProfileSettings& pf = sc.output.profile;
  opt.onOutput = [&](const State& s, const EnergyRow& e) {
    if (base.onOutput) base.onOutput(s, e);
    if (vtk) {
      for (const std::string& f : vtk->nextFiles()) vtkInto->add(f);
      vtk->write(s.e, s.t, s.bodies.q);
    }
    if (!extras.plots) return;
    d.t.push_back(s.t);
    for (size_t k = 0; k < sc.output.points.size(); ++k) {
      const TrackedPoint& p = sc.output.points[k];
      const Vec3 r = materialPosition(sc.model, s.e, p.element, p.xi, p.eta, p.zeta);
      for (int c = 0; c < 3; ++c) d.pts[3 * k + c].push_back(r[c]);
    }
    const double v[7] = {e.kinetic, e.strain, e.gravity, e.externalWork, e.constraintWork, e.dissipated, e.total};
    for (int k = 0; k < 7; ++k) d.energy[k].y.push_back(v[k]);
    if (pf.enabled && (pf.time < 0 || d.profileTime < 0 || std::abs(s.t - pf.time) < std::abs(d.profileTime - pf.time))) {
      d.profileState = s.e;
      d.profileTime = s.t;
    }
  };
  const RunSummary sum = from ? resumeScene(sc, *from, opt) : runScene(sc, opt);
  if (extras.plots && !d.t.empty() && opt.folder) writeRunPlots(sc, d, *opt.folder, err);
  return sum;
}

}  // namespace ancf::cli
