#include "Cli.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "ArgParse.hpp"
#include "BenchCommand.hpp"
#include "BoundedRead.hpp"
#include "GuiOptions.hpp"
#include "HelpText.hpp"
#include "Eval.hpp"
#include "Format.hpp"
#include "PaceWarning.hpp"
#include "ProgressObserver.hpp"
#include "ModesCommand.hpp"
#include "PlotCommand.hpp"
#include "RenderCommands.hpp"
#include "Run.hpp"
#include "Scene.hpp"
#include "StopOnSignals.hpp"
#include "StudyCommand.hpp"

namespace ancf::cli {

namespace {

/// The exit codes of every command (the end of `ancf --help`).
const char* kExitCodes =
    "'ancf COMMAND --help' describes each command. Exit codes: 0 success, 1 usage error, 2 bad scene or request, 3 "
    "failed "
    "analysis, 4 other errors (a missing tool such as ffmpeg, a file that cannot be written, an internal error).\n";

const OptionSpec kSetOption{"--set", "key=value",
                            "Override any scene value by its JSON path, e.g. `--set analysis.dt=5e-4` or "
                            "`--set 'loads[0].g=[0,0,-1.62]'`; repeatable.",
                            Use::Repeatable};

const CommandSpec& runSpec() {
  static const CommandSpec spec{
      "ancf run",
      "scene",
      "run the scene's analysis (kinematic, static, explicit, implicit), or resume it",
      {{"--out", "DIR",
        "Write into DIR (default `out/<scene file name>`): points.csv (t,NAME_x,NAME_y,NAME_z,...: one row per output "
        "step, one triple per tracked point), energy.csv (t,kinetic,strain,gravity,external_work,constraint_work,"
        "dissipated,total,error [J], and inverted_points: the quadrature points with det F <= 0 when "
        "analysis.inversion = \"warn\") and summary.json (steps, Newton iterations, wall time, energy error, how the "
        "run ended)."},
       {"--vtk", "DIR",
        "Write a VTK series into DIR: per output step one surface_NNNNN.vtp (the mid-surface with all fields) and "
        "nodes_NNNNN.vtp (the nodes with r_x, r_y, r_z vectors), and run.pvd, which ParaView opens as a time series."},
       {"--plots", "",
        "Write PNG plots with their CSV into DIR/plots: each tracked point against time, the energies, and the profile "
        "of output.profile."},
       {"--checkpoint-every", "T",
        "Write DIR/checkpoint.json (the scene and the whole state, exact to the last bit) every T of simulated time "
        "(of "
        "load level in a static analysis) and when the run ends, however it ends: completed, numerical trouble, SIGINT "
        "or SIGTERM."},
       {"--resume", "DIR",
        "Continue the run of DIR/checkpoint.json (give no scene) to its t_end, or to the t_end given with "
        "`--set analysis.t_end=T`, appending to DIR's points.csv and energy.csv: the files and the state are the same "
        "as those of a run that never stopped. --vtk and --plots are not available with --resume.",
        Use::InsteadOfOperand},
       {"--replay-pulls", "FILE",
        "Apply the pull events of FILE (a pulls.csv that a run with pulls wrote: "
        "t,event,element,xi,eta,target_x,target_y,target_z,k,c; the spring-damper from a material point of the "
        "mid-surface to a target point that the GUI's Ctrl+drag gives) to this run of an explicit or implicit "
        "analysis: the run is bit-identical to the one recorded, and writes its pulls.csv again. Not with --resume "
        "(a checkpoint carries its pulls)."},
       {"--replay-edits", "FILE",
        "Apply the live edits of FILE (an edits.csv that a run with edits wrote, or the GUI's Save run record: "
        "t,edit,value_1,value_2,value_3 with edit gravity (g_x, g_y, g_z), load_scale (s), damping (alpha, beta) or "
        "play_speed (the GUI's speed of play: recorded, changing nothing)) "
        "to this run of an explicit or implicit analysis, each from the first step at or after its t: with the same "
        "--replay-pulls the run is bit-identical to the one recorded, and writes its edits.csv again. Not with "
        "--resume (a checkpoint carries its edits)."},
       kSetOption,
       {"--quiet", "", "No progress line on stderr (without it, one is shown when stderr is a terminal)."}},
      "Runs the scene's analysis (kinematic, static, explicit or implicit), or continues a checkpointed run, and "
      "writes its results into the folder of --out.",
      "Exit 3 when the analysis stops on numerical trouble; the files written up to then are complete and summary.json "
      "says what happened. SIGINT or SIGTERM stops the run before its next Newton iteration (exit 130 or 143, files "
      "complete); a second one ends the program at once."};
  return spec;
}

const CommandSpec& validateSpec() {
  static const CommandSpec spec{
      "ancf validate",
      "scene",
      "check a scene against the format and build its model",
      {kSetOption},
      "Checks a scene against the format (docs/scene-format.md) and builds its model. Prints every problem with its "
      "JSON path, or that the scene is fine.",
      "Exit 2 when it is not."};
  return spec;
}

const CommandSpec& evalSpec() {
  static const CommandSpec spec{
      "ancf eval",
      "request",
      "evaluate one element (JSON request in, JSON out)",
      {},
      "Evaluates one Mikkola-Shabana plate element. The request (a file, or - for standard input):\n"
      "  {\"element\": {\"a\": .., \"b\": .., \"t\": ..}, \"material\": {\"E\": .., \"nu\": .., \"rho\": ..},\n"
      "   \"quadrature\": {\"in_plane\": 5, \"thickness\": 3}, \"e\": [48 numbers], \"e0\": [48 numbers],\n"
      "   \"compute\": [\"mass\", \"force\", \"energy\", \"stiffness\", \"fundamental_form\", \"stress\"],\n"
      "   \"points\": [[xi, eta], ...], \"zeta\": 0}\n"
      "e0 is optional (default: flat, node A at the origin, identity gradients); points only for fundamental_form "
      "and stress, zeta (the stress points' thickness coordinate, -0.5..0.5) only for stress. "
      "Layout of e: nodes A, B, C, D, each [r, r_x, r_y, r_z].",
      "Prints one JSON object: mass and stiffness as 48 rows of 48, force (Q_k = +dU/de) as 48 numbers, energy (U), "
      "fundamental_form as [{\"xi\", \"eta\", \"E\", \"F\", \"G\"}], stress as [{\"xi\", \"eta\", \"zeta\", "
      "\"green_strain\", \"pk2\", \"von_mises\"}] (tensors as [xx, yy, zz, xy, yz, xz]: the strain of "
      "element.formulation and its second Piola-Kirchhoff stress), with full double precision.",
      "REQUEST.json | -"};
  return spec;
}

const CommandSpec& schemaSpec() {
  static const CommandSpec spec{"ancf schema",
                                "",
                                "print the scene format reference (docs/scene-format.md)",
                                {},
                                "Prints the reference of the scene format (the text of docs/scene-format.md)."};
  return spec;
}

const CommandSpec& helpSpec() {
  static const CommandSpec spec{
      "ancf help",
      "",
      "list the commands; --markdown: the reference of every command (docs/cli.md)",
      {{"--markdown", "", "Print the reference of every command (docs/cli.md)."}},
      "Prints the list of commands; with --markdown, the reference of every command's options (the text of "
      "docs/cli.md)."};
  return spec;
}

struct SceneArgs {
  std::string scene, outDir, vtkDir, resumeDir, replayPulls, replayEdits;
  std::vector<std::string> sets;
  bool quiet = false, plots = false;
  double checkpointEvery = 0;
};

bool parseSceneArgs(const std::vector<std::string>& a, SceneArgs& sa, const CommandSpec& spec, std::ostream& err) {
  ParsedArgs p;
  if (!parseArgs(spec, a, 1, p, err)) return false;
  sa.scene = p.positionals.empty() ? "" : p.positionals[0];
  sa.sets = p.all("--set");
  sa.outDir = p.value("--out");
  sa.vtkDir = p.value("--vtk");
  sa.resumeDir = p.value("--resume");
  sa.replayPulls = p.value("--replay-pulls");
  sa.replayEdits = p.value("--replay-edits");
  sa.quiet = p.has("--quiet");
  sa.plots = p.has("--plots");
  if (p.has("--checkpoint-every")) {
    const std::string v = p.value("--checkpoint-every");
    if (!parseNumber(v, sa.checkpointEvery) || !(sa.checkpointEvery > 0)) {
      err << "ancf " << a[0] << ": --checkpoint-every takes a positive time, not \"" << v << "\"\n";
      return false;
    }
  }
  if (!sa.resumeDir.empty()) {
    if (!sa.scene.empty()) {
      err << "ancf " << a[0] << ": --resume continues the scene of its checkpoint; give no scene (got " << sa.scene
          << ")\n";
      return false;
    }
    if (!sa.outDir.empty() && sa.outDir != sa.resumeDir) {
      err << "ancf " << a[0] << ": a resumed run writes into its own directory " << sa.resumeDir << ", not --out "
          << sa.outDir << "\n";
      return false;
    }
    if (!sa.replayPulls.empty() || !sa.replayEdits.empty()) {
      err << "ancf " << a[0] << ": --replay-pulls and --replay-edits are not available with --resume (the checkpoint "
          << "carries its pulls and edits)\n";
      return false;
    }
    if (!sa.vtkDir.empty() || sa.plots) {
      err << "ancf " << a[0]
          << ": --vtk and --plots are not available with --resume (their series would start at the checkpoint)\n";
      return false;
    }
    return true;
  }
  if (sa.scene.empty()) {
    err << "ancf " << a[0] << ": no scene given (see 'ancf " << a[0] << " --help')\n";
    return false;
  }
  return true;
}

int cmdRun(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) return out << commandHelp(runSpec()), Ok;
  SceneArgs sa;
  if (!parseSceneArgs(a, sa, runSpec(), err)) return Usage;
  const bool resuming = !sa.resumeDir.empty();
  Checkpoint checkpoint;
  if (resuming) {
    checkpoint = readCheckpoint(sa.resumeDir + "/checkpoint.json");
    sa.outDir = sa.resumeDir;
    if (sa.checkpointEvery == 0) sa.checkpointEvery = checkpoint.every;
    ++checkpoint.state.record.resumes;
  }
  const Scene sc = resuming ? checkpointScene(checkpoint, sa.sets) : loadSceneFile(sa.scene, sa.sets);
  if (sa.outDir.empty()) sa.outDir = "out/" + std::filesystem::path(sa.scene).stem().string();
  StopOnSignals signals;
  ProgressObserver progress(!sa.quiet);
  RunOptions opt;
  opt.outDir = sa.outDir;
  opt.stop = signals.flag();
  opt.checkpointEvery = sa.checkpointEvery;
  if (!sa.replayPulls.empty()) opt.pulls = readPullsCsv(sa.replayPulls);
  if (!sa.replayEdits.empty()) opt.edits = readEditsCsv(sa.replayEdits);
  opt.observers.push_back(&progress);
  PaceWarning pace(err);
  opt.observers.push_back(&pace);
  const RunSummary s = runWithExtras(sc, opt, {sa.vtkDir, sa.plots}, err, resuming ? &checkpoint : nullptr);
  for (const std::string& w : s.warnings) err << "warning: " << w << "\n";
  const std::string resumeHint = opt.checkpointEvery > 0 ? "; continue with: ancf run --resume " + sa.outDir : "";
  if (s.status == RunStatus::Stopped) {
    err << "ancf run: stopped" << (signals.signal() ? " by signal " + std::to_string(signals.signal()) : std::string())
        << " at t = " << formatNumber(s.tReached) << "; the files in " << sa.outDir << " are complete" << resumeHint
        << "\n";
    return signals.signal() ? 128 + signals.signal() : AnalysisFailed;
  }
  if (!s.ok()) {
    err << "ancf run: the analysis failed: " << s.message << "\n"
        << "results up to then are in " << sa.outDir << "\n";
    return AnalysisFailed;
  }
  out << sc.name << ": " << s.analysis << " analysis completed, " << s.steps << " steps, " << s.newtonIterations
      << " Newton iterations, " << s.wallSeconds << " s; max energy error " << s.maxEnergyError << "; results in "
      << sa.outDir << "\n";
  return Ok;
}

int cmdValidate(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) return out << commandHelp(validateSpec()), Ok;
  SceneArgs sa;
  if (!parseSceneArgs(a, sa, validateSpec(), err)) return Usage;
  const Scene sc = loadSceneFile(sa.scene, sa.sets);
  out << sa.scene << ": the scene is fine (" << sc.model.mesh.elementCount() << " elements, " << sc.model.dofCount()
      << " coordinates, " << sc.model.freeCount() << " free; " << AnalysisSettings::kindName(sc.analysis.kind)
      << " analysis)\n";
  return Ok;
}

int cmdEval(const std::vector<std::string>& a, std::istream& in, std::ostream& out, std::ostream& err) {
  if (wantsHelp(a)) return out << commandHelp(evalSpec()), Ok;
  if (a.size() != 2) {
    err << "ancf eval: give one request file, or - for standard input (see 'ancf eval --help')\n";
    return Usage;
  }
  std::optional<std::string> text;
  std::string source = a[1];
  if (a[1] == "-") {
    text = readUpTo(in, kSceneFileLimit);
    source = "<stdin>";
  } else {
    const FileText f = readFileUpTo(a[1], kSceneFileLimit);  // never waits on a FIFO without a writer
    if (f.status == FileText::Status::CannotOpen || f.status == FileText::Status::FifoWithoutWriter) {
      err << "ancf eval: " << a[1] << (f.status == FileText::Status::CannotOpen ? ": cannot open the file" : " ")
          << (f.status == FileText::Status::CannotOpen ? "" : fifoWithoutWriterSentence()) << "\n";
      return BadScene;
    }
    if (f.status == FileText::Status::Read) text = f.text;
  }
  if (!text) {
    err << "ancf eval: " << source << " " << tooLargeSentence(kSceneFileLimit, "a request") << "\n";
    return BadScene;
  }
  Json request;
  try {
    request = parseJsonText(*text, source);
  } catch (const SceneLoadError& e) {  // a request, not a scene (issue 23, item 17)
    throw SceneLoadError(source, e.issues, "(request)");
  }
  const Json reply = evaluateElementRequest(request);
  out << reply.dump() << "\n";
  return Ok;
}

}  // namespace

/// Every command's table, in the order of docs/cli.md.
std::vector<const CommandSpec*> commandSpecs() {
  return {&runSpec(),  &renderSpec(), &evalSpec(),  &studySpec(), &validateSpec(), &schemaSpec(),
          &plotSpec(), &modesSpec(),  &benchSpec(), &helpSpec(),  &guiSpec()};
}

namespace {

/// `ancf --help`: the commands (each with its positional) and their summaries, and the exit codes.
std::string programUsage() {
  std::vector<std::pair<std::string, std::string>> items;
  for (const CommandSpec* c : commandSpecs())
    if (c->program.rfind("ancf ", 0) == 0) {
      const std::string operand = usageOperand(*c);
      items.emplace_back(c->program.substr(5) + (operand.empty() ? "" : " " + operand), c->summary);
    }
  return "usage: ancf COMMAND [options]\n\ncommands:\n" + termList(items, 28) + "\n" + helpProse(kExitCodes);
}

}  // namespace

/// `ancf help [--markdown]`.
int cmdHelp(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  ParsedArgs p;
  if (!parseArgs(helpSpec(), a, 1, p, err)) return Usage;
  out << (p.has("--markdown") ? commandsMarkdown(commandSpecs()) : programUsage());
  return Ok;
}

/// The command itself (run() adds the check that its output was written).
int dispatch(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

int run(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  if (args.size() > 1 && args[0] == "help" && !wantsHelp(args)) return cmdHelp(args, out, err);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? err : out) << programUsage();
    return args.empty() ? Usage : Ok;
  }
  const std::string& cmd = args[0];
  const int code = dispatch(args, in, out, err);
  // Output that could not be written (a full disk, a closed pipe, /dev/full) is a failure.
  out.flush();
  if (!out) {
    err << "ancf " << cmd << ": cannot write the output (standard output failed: full disk or closed pipe?)\n";
    return code == Ok ? Internal : code;
  }
  return code;
}

int dispatch(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  const std::string& cmd = args[0];
  try {
    if (cmd == "run") return cmdRun(args, out, err);
    if (cmd == "eval") return cmdEval(args, in, out, err);
    if (cmd == "validate") return cmdValidate(args, out, err);
    if (cmd == "study") return studyCommand(args, out, err);
    if (cmd == "render") {
      if (wantsHelp(args)) return out << commandHelp(renderSpec()), Ok;
      return renderCommand(args, out, err);
    }
    if (cmd == "modes") {
      if (wantsHelp(args)) return out << commandHelp(modesSpec()), Ok;
      return modesCommand(args, out, err);
    }
    if (cmd == "plot") {
      if (wantsHelp(args)) return out << commandHelp(plotSpec()), Ok;
      return plotCommand(args, out, err);
    }
    if (cmd == "bench") {
      if (wantsHelp(args)) return out << commandHelp(benchSpec()), Ok;
      return benchCommand(args, out, err);
    }
    if (cmd == "schema") {
      if (wantsHelp(args)) return out << commandHelp(schemaSpec()), Ok;
      ParsedArgs p;
      if (!parseArgs(schemaSpec(), args, 1, p, err)) return Usage;
      out << sceneFormatMarkdown();
      return Ok;
    }
    err << "ancf: unknown command \"" << cmd << "\"";
    for (const char* c : {"run", "render", "eval", "validate", "schema", "study", "plot", "modes", "bench"})
      if (editDistance(cmd, c) <= 2) err << "; did you mean \"" << c << "\"?";
    err << "\n" << programUsage();
    return Usage;
  } catch (const SceneError& e) {
    err << e.what() << "\n";
    return BadScene;
  } catch (const NumericalError& e) {
    err << "ancf " << cmd << ": " << e.what() << "\n";
    return AnalysisFailed;
  } catch (const std::invalid_argument& e) {  // e.g. an unknown field name
    err << "ancf " << cmd << ": " << e.what() << "\n";
    return Usage;
  } catch (const std::exception& e) {  // a missing tool, an unwritable file, or a bug
    err << "ancf " << cmd << ": " << e.what() << "\n";
    return Internal;
  }
}

}  // namespace ancf::cli
