// Running and playing back in the main window: Play / Pause (Space) / Step / Stop / Reset run,
// every snapshot kept in a bounded history and a time slider that scrubs through it while the
// run goes on, a live panel (t or the load factor τ, step size, Newton iterations, progress, the
// end status), and the color range (automatic or fixed). Edits and resets forget the run, so no
// frame of an old shape is ever shown again.
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QVBoxLayout>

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
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { restartClock(); });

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
    if (updatingSlider_ || history_.empty()) return;
    following_ = i == static_cast<int>(history_.size()) - 1;
    replaying_ = false;
    showSnapshot(i);
    restartClock();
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
      for (const auto& s : history_) states.push_back(s->e);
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

  const size_t bytes = sizeof(Snapshot) + 8 * static_cast<size_t>(scene_.model.dofCount());
  maxHistory_ = std::clamp<size_t>((256u << 20) / bytes, 100, 20000);  // about 256 MB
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
  clockStart_ = std::chrono::steady_clock::now();
  clockT0_ = shownIndex_ >= 0 && shownIndex_ < static_cast<int>(history_.size()) ? history_[shownIndex_]->t
             : history_.empty()                                                  ? 0.0
                                                                                 : history_.back()->t;
}

void MainWindow::play() {
  const bool scrubbedBack = !history_.empty() && shownIndex_ >= 0 && shownIndex_ < static_cast<int>(history_.size()) - 1;
  if (!worker_.running() && scrubbedBack) {  // a finished run: replay it from the slider
    replaying_ = true;
    following_ = true;
    restartClock();
    playAction_->setText("Pause");
    return;
  }
  if (worker_.running()) {  // paused: on from where it held
    worker_.resume();
    following_ = true;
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
    following_ = true;
    status_->setText("running…");
    clockStart_ = std::chrono::steady_clock::now();
    clockT0_ = 0;
  }
  replaying_ = false;
  wasRunning_ = true;
  playAction_->setText("Pause");
  updatePanel();
}

void MainWindow::pause() {
  worker_.pause();
  if (replaying_) {
    replaying_ = false;
    following_ = false;  // hold on the frame shown
  }
  playAction_->setText("Play");
  updatePanel();
}

void MainWindow::togglePlay() {
  if ((worker_.running() && !worker_.paused()) || replaying_) pause();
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
  following_ = true;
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
  history_.clear();
  following_ = true;
  replaying_ = false;
  shownIndex_ = -1;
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
    updatePanel();
  }
}

void MainWindow::showSnapshot(int i) {
  if (history_.empty()) return;
  if (i < 0 || i >= static_cast<int>(history_.size())) i = static_cast<int>(history_.size()) - 1;
  shownIndex_ = i;
  const Snapshot& s = *history_[i];
  if (history_[i] != shownSnapshot_) {  // not sampled again while the run adds snapshots
    shownSnapshot_ = history_[i];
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
                            .arg(history_.size()));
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
  if (!fresh.empty()) {
    for (auto& s : fresh) history_.push_back(s);
    bool thinned = false;
    if (history_.size() > maxHistory_) {
      thinned = true;  // every second one goes; the first and the newest stay
      std::vector<std::shared_ptr<const Snapshot>> kept;
      for (size_t i = 0; i < history_.size(); i += 2) kept.push_back(history_[i]);
      if (kept.back() != history_.back()) kept.push_back(history_.back());
      history_.swap(kept);
      if (!following_) shownIndex_ = std::min<int>(shownIndex_ / 2, static_cast<int>(history_.size()) - 1);
    }
    if (thinned) plot_->reset(history_);
    else plot_->append(fresh);
    updatingSlider_ = true;
    slider_->setEnabled(true);
    slider_->setRange(0, static_cast<int>(history_.size()) - 1);
    updatingSlider_ = false;
    if (!following_) showSnapshot(shownIndex_);
    else if (playbackSpeed() <= 0 && !replaying_) showSnapshot(-1);
    const Snapshot& s = *history_.back();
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
  if (following_ && !history_.empty() && (replaying_ || (playbackSpeed() > 0 && worker_.running() && !worker_.paused()))) {
    std::vector<double> times(history_.size());
    for (size_t k = 0; k < history_.size(); ++k) times[k] = history_[k]->t;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart_).count();
    const int i = playbackIndex(times, clockT0_, playbackSpeed() > 0 ? playbackSpeed() : 1.0, elapsed);
    if (i != shownIndex_) showSnapshot(i);
    if (replaying_ && i == static_cast<int>(history_.size()) - 1) {
      replaying_ = false;
      playAction_->setText("Play");
    }
  }
  if (wasRunning_ && !runningBefore) {
    wasRunning_ = false;
    if (shownIndex_ >= 0) {  // the run ended: the square and editability of the frame shown, now final
      view_->markElement(invertedElementAt(shownIndex_));
      view_->setEditable(shownSnapshot_ && shownSnapshot_->e == shape_);
    } else if (history_.empty()) {
      view_->setEditable(true);  // it ended before its first snapshot: the shape is what is shown
    }
    status_->setText(status_->text() + " — " + QString::fromStdString(worker_.lastStatus()));
    // Real-time playback behind the finished run goes on to its end on the same clock (a
    // replay), not stopping where the computation did.
    const bool behind = following_ && playbackSpeed() > 0 && !worker_.paused() && !history_.empty() &&
                        shownIndex_ < static_cast<int>(history_.size()) - 1;  // −1: none shown yet
    if (behind && !replaying_) replaying_ = true;
    playAction_->setText(replaying_ ? "Pause" : "Play");
    updatePanel();
  }
}

int MainWindow::invertedElementAt(int i) const {
  if (i < 0 || i >= static_cast<int>(history_.size())) return -1;
  const Snapshot& s = *history_[i];
  // analysis.inversion = "warn": marked at the frames with det F <= 0 somewhere.
  if (s.energy.invertedPoints > 0 && s.record.inversion.happened()) return s.record.inversion.element;
  // "stop": the run failed right after its last stored frame.
  if (i == static_cast<int>(history_.size()) - 1 && !worker_.running()) return worker_.lastInvertedElement();
  return -1;
}

QString MainWindow::panelText() const { return panel_ ? panel_->text() : QString(); }

void MainWindow::updatePanel() {
  if (!panel_) return;
  const bool statics = scene_.analysis.kind == AnalysisSettings::Kind::Static;
  QStringList lines;
  lines << QString("%1 analysis").arg(AnalysisSettings::kindName(scene_.analysis.kind));
  if (scene_.analysis.kind == AnalysisSettings::Kind::Kinematic) lines << "(the shape only: nothing to run)";
  const auto s = history_.empty() ? nullptr : history_.back();
  if (s) {
    if (statics) lines << QString("load factor τ = %1").arg(s->t, 0, 'f', 4);
    else lines << QString("t = %1 s of %2 s").arg(s->t, 0, 'f', 4).arg(scene_.analysis.tEnd, 0, 'g', 6);
    lines << QString("progress %1 %").arg(100 * s->progress, 0, 'f', 1);
    const double loadStep = scene_.analysis.steps > 0 ? 1.0 / scene_.analysis.steps : 0;  // nominal Δτ
    lines << QString("step size %1%2").arg(statics ? loadStep : s->record.stepSize, 0, 'g', 4).arg(statics ? "" : " s");
    lines << QString("Newton iterations %1 (last step)").arg(s->record.lastStep.newtonIterations);
    lines << QString("steps %1").arg(s->record.steps);
    lines << QString("energy error %1").arg(s->energy.error, 0, 'g', 3);
    lines << QString("%1 snapshots stored").arg(history_.size());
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
