#include "Run.hpp"

#include <memory>
#include <stdexcept>

#include "AtomicFile.hpp"
#include "Errors.hpp"

namespace ancf {

namespace {

RunSummary runFrom(const Scene& sc, const Checkpoint* from, const RunOptions& opt) {
  if (opt.checkpointEvery > 0) checkCheckpointInterval(opt.checkpointEvery, sc, "--checkpoint-every");
  Simulation sim(sc, opt.stop);
  if (from) sim.restore(from->state);
  if (from && !opt.pulls.empty())
    throw SceneError("a resumed run carries the pulls of its checkpoint; replay pulls into a fresh run only");
  for (const PullEvent& ev : opt.pulls) try {
      sim.addPullEvent(ev);
    } catch (const std::invalid_argument& e) { throw SceneError(std::string("the replayed pulls: ") + e.what()); }
  if (from && !opt.edits.empty())
    throw SceneError("a resumed run carries the edits of its checkpoint; replay edits into a fresh run only");
  for (const LiveEdit& ev : opt.edits) try {
      sim.addEdit(ev);
    } catch (const std::invalid_argument& e) { throw SceneError(std::string("the replayed edits: ") + e.what()); }
  const bool edits = !sim.edits().events.empty();
  const bool records = !sim.pulls().events.empty() || edits;  // pulls.csv, edits.csv
  std::unique_ptr<OutputFolder> own;                          // first: released last, after every file is complete
  std::unique_ptr<CsvOutput> csv;
  std::unique_ptr<SummaryOutput> summary;
  std::unique_ptr<CheckpointOutput> checkpoint;
  std::unique_ptr<PullsOutput> pullsCsv;
  FunctionObserver callback;
  if (!opt.outDir.empty()) {
    OutputFolder* folder = opt.folder;
    if (!folder) {
      const std::string what = "scene " + (sc.name.empty() ? sc.source : sc.name);
      own = from ? OutputFolder::resume(opt.outDir, what, from->run)
                 : std::make_unique<OutputFolder>(opt.outDir, what, kRunFileKinds,
                                                  std::vector<CommandInput>{{"scene", sc.source}});
      folder = own.get();
    }
    for (const char* f : {"points.csv", "energy.csv", "summary.json"}) folder->add(f);
    if (opt.checkpointEvery > 0) folder->add("checkpoint.json");
    if (!sim.pulls().events.empty()) folder->add("pulls.csv");
    if (edits) folder->add("edits.csv");
    if (from) checkCheckpointFiles(*from, sc, opt.outDir);  // before the files are cut back
    summary = std::make_unique<SummaryOutput>(opt.outDir);  // reserves summary.json's space first
    csv = std::make_unique<CsvOutput>(sc, opt.outDir, from ? from->state.record.rowsWritten : -1);
    sim.addObserver(*csv);
    sim.addObserver(*summary);
    if (records) {
      pullsCsv = std::make_unique<PullsOutput>(opt.outDir);
      sim.addObserver(*pullsCsv);
    }
    if (opt.checkpointEvery > 0) {
      checkpoint = std::make_unique<CheckpointOutput>(opt.outDir, opt.checkpointEvery, folder->run());
      sim.addObserver(*checkpoint);
    }
  }
  if (opt.onOutput) {
    callback.onOutput = [&](const Simulation&, const State& s, const EnergyRow& r) { opt.onOutput(s, r); };
    sim.addObserver(callback);
  }
  for (RunObserver* o : opt.observers) sim.addObserver(*o);
  try {
    return sim.run();
  } catch (const std::exception& e) {
    // An output that cannot be written (a full disk, a vanished folder): the run stops there,
    // and summary.json says so where it still can be written.
    if (summary) {
      RunSummary s = sim.summary();
      s.status = RunStatus::Failed;
      s.failureKind = "output";
      s.message = std::string("output failed: ") + e.what();
      try {
        summary->write(s);               // into the space reserved for it
      } catch (const std::exception&) {  // that one cannot be written either: the error says it all
      }
    }
    throw;
  }
}

}  // namespace

RunSummary runScene(const Scene& sc, const RunOptions& opt) { return runFrom(sc, nullptr, opt); }

RunSummary resumeScene(const Scene& sc, const Checkpoint& from, const RunOptions& opt) {
  return runFrom(sc, &from, opt);
}

}  // namespace ancf
