// Running and playing back in the main window: Play / Pause (Space) / Step / Stop / Reset run,
// every snapshot kept in a bounded history and a time slider that scrubs through it while the
// run goes on, a live panel (t or the load factor τ, step size, Newton iterations, progress, the
// end status), and the color range (automatic or fixed). Edits and resets forget the run, so no
// frame of an old shape is ever shown again.
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "LiveControls.hpp"
#include "LivePlot.hpp"
#include <QStatusBar>

#include "MainWindow.hpp"

namespace ancf::ui {

void MainWindow::buildPlayback(QToolBar* tools) {
  playAction_ = tools->addAction("Play", this, &MainWindow::togglePlay);
  playAction_->setShortcut(QKeySequence(Qt::Key_Space));
  playAction_->setToolTip("Play the scene's analysis from the edited shape, or pause / resume it (Space)");
  QAction* step = tools->addAction("Step", this, &MainWindow::stepRun);
  step->setToolTip("Run to the next output, then hold");
  QAction* stop = tools->addAction("Stop", this, &MainWindow::stopAnalysis);
  stop->setToolTip("End the run (its frames stay on the time slider)");
  QAction* reset = tools->addAction("Reset run", this, &MainWindow::resetRun);
  reset->setToolTip("Forget the run and show the edited shape");

  speed_ = new QComboBox(this);
  speed_->addItems({"as computed", "×0.1", "×0.25", "×0.5", "×1", "×2", "×5", "×10"});
  speed_->setToolTip(
      "Playback speed: as fast as the run computes (the newest snapshot), or a multiple of real time "
      "(the run computes ahead; Play on a scrubbed-back or finished run replays it from the slider)");
  tools->addWidget(speed_);
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
    restartClock();
    // Recorded with a running dynamic run, as an edit that changes no number (LiveEdits.hpp).
    if (!worker_.running() || !scene_.analysis.dynamic()) return;
    LiveEdit e;
    e.kind = LiveEdit::Kind::PlaySpeed;
    e.playSpeed = playbackSpeed();
    worker_.postEdit(e);
  });

  // The time slider, under the view.
  auto* bar = new QToolBar("Time", this);
  bar->setObjectName("time");
  addToolBar(Qt::BottomToolBarArea, bar);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, 0);
  slider_->setEnabled(false);
  slider_->setToolTip(
      "Scrub through the stored snapshots (also while the run goes on); at the right end the view follows the run");
  sliderLabel_ = new QLabel(" no run ", this);
  sliderLabel_->setMinimumWidth(170);
  bar->addWidget(new QLabel(" time ", this));
  bar->addWidget(slider_);
  bar->addWidget(sliderLabel_);
  connect(slider_, &QSlider::valueChanged, this, [this](int i) {
    if (updatingSlider_ || play_.empty()) return;
    play_.scrub(i, std::chrono::steady_clock::now());
    showSnapshot(play_.shown);
  });

  // The live panel.
  panel_ = new QLabel(this);
  panel_->setTextFormat(Qt::PlainText);
  panel_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  panel_->setMinimumWidth(230);
  panel_->setMargin(6);
  plot_ = new LivePlot(scene_, this);
  auto* side = new QWidget(this);
  auto* column = new QVBoxLayout(side);
  column->setContentsMargins(0, 0, 0, 0);
  column->addWidget(panel_);
  live_ = new LiveControls(this);
  live_->reset(scene_);
  live_->onEdit = [this](const LiveEdit& e) {
    worker_.postEdit(e);  // taken between two steps, acting from the next one (SolverWorker.hpp)
    status_->setText(QString("%1 edit given: it acts from the next step").arg(nameOf(kLiveEditKinds, e.kind)));
  };
  live_->setVisible(scene_.analysis.dynamic());  // nothing runs live in a static or kinematic analysis
  column->addWidget(live_);
  column->addWidget(plot_, 1);
  auto* dock = new QDockWidget("Run", this);
  dock->setObjectName("run");
  dock->setWidget(side);
  addDockWidget(Qt::RightDockWidgetArea, dock);

  // Color range: automatic, or fixed (the range now, editable).
  tools->addSeparator();
  auto* range = new QComboBox(this);
  range->addItems({"range: automatic", "range: fixed", "range: whole run"});
  range->setToolTip(
      "Automatic: each frame's own range; fixed: the range below, for every frame; whole run: the "
      "field's range over every stored snapshot");
  range->setObjectName("range");
  auto* lo = new QDoubleSpinBox(this);
  auto* hi = new QDoubleSpinBox(this);
  for (QDoubleSpinBox* b : {lo, hi}) {
    b->setRange(-1e12, 1e12);
    b->setDecimals(6);
    b->setEnabled(false);
    b->setToolTip("Fixed color range");
  }
  tools->addWidget(range);
  tools->addWidget(lo);
  tools->addWidget(hi);
  connect(range, &QComboBox::currentIndexChanged, this, [this, lo, hi](int i) {
    lo->setEnabled(i == 1);
    hi->setEnabled(i == 1);
    if (i == 0) return setAutoRange();
    if (i == 2) {
      std::vector<VecX> states;
      for (const auto& s : play_.history()) states.push_back(s->e);
      if (states.empty()) states.push_back(view_->state());
      const auto r = view_->pipeline().fieldRange(states);
      lo->setValue(r[0]);
      hi->setValue(r[1]);
      return setFixedRange(r[0], r[1]);
    }
    const auto r = view_->pipeline().colorRange();
    lo->setValue(r[0]);
    hi->setValue(r[1]);
    setFixedRange(r[0], r[1]);
  });
  auto apply = [this, lo, hi, range] {
    if (range->currentIndex() == 1 && hi->value() > lo->value()) setFixedRange(lo->value(), hi->value());
  };
  connect(lo, &QDoubleSpinBox::editingFinished, this, apply);
  connect(hi, &QDoubleSpinBox::editingFinished, this, apply);

  play_ = Playback(Playback::historyBound(scene_.model.dofCount()));
  updatePanel();
}

void MainWindow::setAutoRange() {
  view_->pipeline().setAutoRange();
  view_->requestRender();
}

void MainWindow::setFixedRange(double lo, double hi) {
  view_->pipeline().setRange(lo, hi);
  view_->requestRender();
}

void MainWindow::runAnalysis() {
  clearRun();
  play();
}

double MainWindow::playbackSpeed() const {
  static const double speeds[] = {0, 0.1, 0.25, 0.5, 1, 2, 5, 10};
  return speed_ ? speeds[speed_->currentIndex()] : 0;
}

void MainWindow::restartClock() {
  play_.speed = playbackSpeed();
  play_.restartClock(std::chrono::steady_clock::now());
}

void MainWindow::play() {
  if (!worker_.running() && play_.scrubbedBack()) {  // a finished run: replay it from the slider
    play_.replaying = true;
    play_.following = true;
    restartClock();
    playAction_->setText("Pause");
    return;
  }
  if (worker_.running()) {  // paused: on from where it held
    worker_.resume();
    play_.following = true;
    restartClock();
  } else {
    clearRun();
    // The edited shape is the run's initial state: a spec change, compiled anew.
    ModelSpec spec = scene_.model.spec();
    spec.initialPositions = shape_;
    try {
      worker_.start(withModel(scene_, std::move(spec)));
    } catch (const SceneError& e) {
      status_->setText(QString("cannot run: %1").arg(e.what()));
      return;
    }
    view_->setEditable(false);  // a run is shown from now on: Reset run to edit
    play_.following = true;
    status_->setText("running…");
    restartClock();  // at t = 0: no snapshot yet
  }
  play_.replaying = false;
  wasRunning_ = true;
  playAction_->setText("Pause");
  updatePanel();
}

void MainWindow::pause() {
  worker_.pause();
  if (play_.replaying) {
    play_.replaying = false;
    play_.following = false;  // hold on the frame shown
  }
  playAction_->setText("Play");
  updatePanel();
}

void MainWindow::togglePlay() {
  if ((worker_.running() && !worker_.paused()) || play_.replaying) pause();
  else play();
}

void MainWindow::stepRun() {
  if (!worker_.running()) {
    clearRun();
    ModelSpec spec = scene_.model.spec();
    spec.initialPositions = shape_;
    try {
      worker_.start(withModel(scene_, std::move(spec)), true);
    } catch (const SceneError& e) {
      status_->setText(QString("cannot run: %1").arg(e.what()));
      return;
    }
    view_->setEditable(false);
    wasRunning_ = true;
  }
  play_.following = true;
  worker_.step();
  playAction_->setText("Play");
}

void MainWindow::stopAnalysis() {
  worker_.stop();
  poll();
  playAction_->setText("Play");
}

void MainWindow::resetRun() {
  clearRun();
  showShape();
  status_->setText("run reset: the edited shape");
}

void MainWindow::clearRun() {
  worker_.clear();
  play_.clear();
  shownSnapshot_ = nullptr;
  wasRunning_ = false;
  view_->markElement(-1);
  if (slider_) {
    updatingSlider_ = true;
    slider_->setRange(0, 0);
    slider_->setEnabled(false);
    updatingSlider_ = false;
    sliderLabel_->setText(" no run ");
    playAction_->setText("Play");
    plot_->reset({});
    live_->reset(scene_);  // a fresh run starts from the scene's values
    updatePanel();
  }
}

void MainWindow::showSnapshot(int i) {
  if (play_.empty()) return;
  if (i < 0 || i >= static_cast<int>(play_.history().size())) i = static_cast<int>(play_.history().size()) - 1;
  play_.shown = i;
  const Snapshot& s = *play_.history()[i];
  if (play_.history()[i] != shownSnapshot_) {  // not sampled again while the run adds snapshots
    shownSnapshot_ = play_.history()[i];
    // A frame of the run is not the shape being edited (t = 0 of a finished run is).
    view_->setEditable(!worker_.running() && s.e == shape_);
    view_->showState(s.e, s.t);
    view_->showBodies(s.bodies);
  }
  view_->markElement(invertedElementAt(i));
  const bool statics = scene_.analysis.kind == AnalysisSettings::Kind::Static;
  sliderLabel_->setText(QString(" %1 = %2%3 (%4/%5) ")
                            .arg(statics ? "τ" : "t")
                            .arg(s.t, 0, 'f', 4)
                            .arg(statics ? "" : " s")
                            .arg(i + 1)
                            .arg(play_.history().size()));
  if (slider_->value() != i) {
    updatingSlider_ = true;
    slider_->setValue(i);
    updatingSlider_ = false;
  }
}

void MainWindow::poll() {
  // Whether the worker runs, read before its snapshots are taken: it publishes its last snapshot
  // before it stops, so a stop seen here comes with every snapshot (read after, a snapshot
  // published in between would overwrite the end status on the next poll).
  const bool runningBefore = worker_.running();
  auto fresh = worker_.takeNew();
  play_.speed = playbackSpeed();
  if (!fresh.empty()) {
    if (play_.append(fresh)) plot_->reset(play_.history());  // thinned
    else plot_->append(fresh);
    updatingSlider_ = true;
    slider_->setEnabled(true);
    slider_->setRange(0, static_cast<int>(play_.history().size()) - 1);
    updatingSlider_ = false;
    if (!play_.following) showSnapshot(play_.shown);
    else if (playbackSpeed() <= 0 && !play_.replaying) showSnapshot(-1);
    const Snapshot& s = *play_.history().back();
    QString line = QString("%1 = %2, energy error %3")
                       .arg(scene_.analysis.kind == AnalysisSettings::Kind::Static ? "τ" : "t")
                       .arg(s.t, 0, 'f', 4)
                       .arg(s.energy.error, 0, 'g', 3);
    if (s.energy.invertedPoints > 0)  // analysis.inversion = "warn": the run goes on, and says so
      line += QString(", %1 quadrature points with det F <= 0").arg(s.energy.invertedPoints);
    status_->setText(line);
    updatePanel();
  }
  // Playback at a multiple of real time (or a replay): the snapshot the clock has reached.
  if (play_.clockDrives(worker_.running() && !worker_.paused())) {
    const int i = play_.clockIndex(std::chrono::steady_clock::now());
    if (i != play_.shown) showSnapshot(i);
    if (play_.replaying && i == static_cast<int>(play_.history().size()) - 1) {
      play_.replaying = false;
      playAction_->setText("Play");
    }
  }
  if (wasRunning_ && !runningBefore) {
    wasRunning_ = false;
    if (play_.shown >= 0) {  // the run ended: the square and editability of the frame shown, now final
      view_->markElement(invertedElementAt(play_.shown));
      view_->setEditable(shownSnapshot_ && shownSnapshot_->e == shape_);
    } else if (play_.empty()) {
      view_->setEditable(true);  // it ended before its first snapshot: the shape is what is shown
    }
    status_->setText(status_->text() + " — " + QString::fromStdString(worker_.lastStatus()));
    // Real-time playback behind the finished run goes on to its end on the same clock (a
    // replay), not stopping where the computation did.
    if (play_.behindAtEnd(worker_.paused())) play_.replaying = true;
    playAction_->setText(play_.replaying ? "Pause" : "Play");
    updatePanel();
  }
}

int MainWindow::invertedElementAt(int i) const {
  if (i < 0 || i >= static_cast<int>(play_.history().size())) return -1;
  const Snapshot& s = *play_.history()[i];
  // analysis.inversion = "warn": marked at the frames with det F <= 0 somewhere.
  if (s.energy.invertedPoints > 0 && s.record.inversion.happened()) return s.record.inversion.element;
  // "stop": the run failed right after its last stored frame.
  if (i == static_cast<int>(play_.history().size()) - 1 && !worker_.running()) return worker_.lastInvertedElement();
  return -1;
}

QString MainWindow::panelText() const { return panel_ ? panel_->text() : QString(); }

void MainWindow::updatePanel() {
  if (!panel_) return;
  live_->setEnabled(worker_.running() && scene_.analysis.dynamic());
  const bool statics = scene_.analysis.kind == AnalysisSettings::Kind::Static;
  QStringList lines;
  lines << QString("%1 analysis").arg(AnalysisSettings::kindName(scene_.analysis.kind));
  if (scene_.analysis.kind == AnalysisSettings::Kind::Kinematic) lines << "(the shape only: nothing to run)";
  const auto s = play_.empty() ? nullptr : play_.history().back();
  if (s) {
    if (statics) lines << QString("load factor τ = %1").arg(s->t, 0, 'f', 4);
    else lines << QString("t = %1 s of %2 s").arg(s->t, 0, 'f', 4).arg(scene_.analysis.tEnd, 0, 'g', 6);
    lines << QString("progress %1 %").arg(100 * s->progress, 0, 'f', 1);
    const double loadStep = scene_.analysis.steps > 0 ? 1.0 / scene_.analysis.steps : 0;  // nominal Δτ
    lines << QString("step size %1%2").arg(statics ? loadStep : s->record.stepSize, 0, 'g', 4).arg(statics ? "" : " s");
    lines << QString("Newton iterations %1 (last step)").arg(s->record.lastStep.newtonIterations);
    lines << QString("steps %1").arg(s->record.steps);
    lines << QString("energy error %1").arg(s->energy.error, 0, 'g', 3);
    if (s->pull)  // the pull acting at the snapshot (Ctrl+drag)
      lines << QString("pull |F| = %1 N at element %2 (ξ, η) = (%3, %4)")
                   .arg(s->pullForce.norm(), 0, 'g', 4)
                   .arg(s->pull->element)
                   .arg(s->pull->xi, 0, 'f', 3)
                   .arg(s->pull->eta, 0, 'f', 3);
    if (scene_.analysis.dynamic()) lines << QString("external work W_ext %1 J").arg(s->energy.externalWork, 0, 'g', 4);
    lines << QString("%1 snapshots stored").arg(play_.history().size());
    if (s->record.inversion.happened())
      lines << QString("element %1 inverted (det F <= 0) first at t = %2 (red square)")
                   .arg(s->record.inversion.element)
                   .arg(s->record.inversion.t, 0, 'g', 4);
  }
  if (!worker_.running() && worker_.lastInvertedElement() >= 0 && !(s && s->record.inversion.happened()))
    lines << QString("element %1 inverted: the run stopped (red square)").arg(worker_.lastInvertedElement());
  lines << (worker_.running()
                ? (worker_.paused() ? "paused" : "running")
                : (worker_.lastStatus().empty() ? "not started" : QString::fromStdString(worker_.lastStatus())));
  panel_->setWordWrap(true);
  panel_->setText(lines.join("\n"));
}

}  // namespace ancf::ui
