// Export from the window: a screenshot PNG of the view and a movie of the recorded history,
// written by render/'s own writers (render::writePng, render::MovieWriter: the code `ancf render`
// uses), from frames grabbed from the view's framebuffer. The movie holds the camera and the
// color range fixed over the run (as `ancf render --movie` does) and hides the handles; the
// view gets its camera, range and handles back afterwards.
#include <QFileDialog>
#include <QImage>
#include <QMenu>
#include <QPainter>
#include <QProgressDialog>
#include <QStatusBar>

#include <cstdio>

#include "MainWindow.hpp"
#include "Movie.hpp"
#include "VtkExport.hpp"

#include <filesystem>

namespace ancf::ui {

QImage MainWindow::windowImage() {
  QImage img = grab().toImage().convertToFormat(QImage::Format_RGB32);
  QImage view = view_->grabFramebuffer();  // in device pixels
  view.setDevicePixelRatio(img.devicePixelRatio());
  QPainter painter(&img);  // in the window's logical pixels
  painter.drawImage(view_->mapTo(this, QPoint(0, 0)), view);
  return img;
}

render::Frame MainWindow::grabFrame() {
  QImage img = view_->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  render::Frame f;
  f.width = img.width() & ~1;  // even sizes: what movie encoders need
  f.height = img.height() & ~1;
  f.rgb.resize(static_cast<size_t>(f.width) * f.height * 3);
  for (int y = 0; y < f.height; ++y) {
    const uchar* row = img.constScanLine(y);
    std::copy(row, row + 3 * f.width, f.rgb.begin() + static_cast<size_t>(y) * f.width * 3);
  }
  return f;
}

void MainWindow::buildExportMenu() {
  QAction* png = exportMenu_->addAction("Screenshot PNG…", this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, "Save a screenshot",
                                                   QString::fromStdString(scene_.name) + ".png", "PNG images (*.png)");
    if (!p.isEmpty()) exportPng(p.endsWith(".png") ? p : p + ".png");
  });
  png->setToolTip("The view as it is now, as a PNG image");
  QAction* movie = exportMenu_->addAction("Movie of the run…", this, [this] {
    const QString p = QFileDialog::getSaveFileName(
        this, "Save a movie of the run", QString::fromStdString(scene_.name) + ".mp4", "Movies (*.mp4 *.ogv)");
    if (!p.isEmpty()) exportMovie(p, 30);
  });
  movie->setToolTip("Every stored snapshot of the run, one frame each, camera and color range fixed");
  QAction* vtk = exportMenu_->addAction("VTK series of the run…", this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, "A folder for the VTK series (run.pvd)");
    if (!d.isEmpty()) exportVtkSeries(d);
  });
  vtk->setToolTip(
      "Every stored snapshot as VTK files (surface with every field, nodes with their gradients) and run.pvd for "
      "ParaView, as ancf run --vtk writes them");
}

bool MainWindow::exportVtkSeries(const QString& dir) {
  if (play_.empty()) {
    report("No run to export", "Play the analysis first: the series holds its stored snapshots.");
    return false;
  }
  const auto snaps = play_.history();
  QProgressDialog progress("Writing the VTK series to " + dir, "Cancel", 0, static_cast<int>(snaps.size()), this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(500);
  try {
    std::filesystem::create_directories(dir.toStdString());
    render::VtkSeriesWriter writer(scene_.model, dir.toStdString(), scene_.output.sampling, scene_.output.zeta);
    writer.setBodies(render::BodySet(scene_));  // bodies_NNNNN.vtp in a multibody scene
    for (size_t i = 0; i < snaps.size(); ++i) {
      writer.write(snaps[i]->e, snaps[i]->t, snaps[i]->bodies);
      progress.setValue(static_cast<int>(i + 1));
      if (progress.wasCanceled()) break;  // what is written is a complete, openable series
    }
    status_->setText(QString("wrote %1 steps to %2/run.pvd").arg(writer.steps()).arg(dir));
  } catch (const std::exception& e) {
    report("Cannot write the VTK series", QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::exportPng(const QString& path) {
  try {
    render::writePng(grabFrame(), path.toStdString());
  } catch (const std::exception& e) {
    report("Cannot write the screenshot", QString::fromStdString(e.what()));
    return false;
  }
  status_->setText("wrote " + path);
  return true;
}

bool MainWindow::exportMovie(const QString& path, double fps) {
  if (play_.empty()) {
    report("No run to record", "Play the analysis first: the movie shows its stored snapshots.");
    return false;
  }
  if (worker_.running()) pause();
  const auto snaps = play_.history();  // the run may not add to what is recorded
  std::vector<VecX> states;
  for (const auto& s : snaps) states.push_back(s->e);
  render::SurfacePipeline& pipe = view_->pipeline();
  const bool wasAuto = pipe.autoRange();
  const auto oldRange = pipe.colorRange();
  const auto range = pipe.fieldRange(states);
  const render::SurfacePipeline::CameraState camera = pipe.camera();  // the user's, put back after
  pipe.setRange(range[0], range[1]);
  pipe.fitCamera(states);
  view_->setHandlesVisible(false);
  QProgressDialog progress("Writing " + path, "Cancel", 0, static_cast<int>(snaps.size()), this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(500);
  bool ok = true, cancelled = false;
  exporting_ = true;  // closing the window now cancels the export (closeEvent)
  closeRequested_ = false;
  try {
    const render::Frame first = grabFrame();
    render::MovieWriter mw(path.toStdString(), first.width, first.height, fps);
    for (size_t i = 0; i < snaps.size() && ok; ++i) {
      view_->showStateNow(snaps[i]->e, snaps[i]->t);
      view_->showBodies(snaps[i]->bodies);
      mw.add(grabFrame());
      progress.setValue(static_cast<int>(i + 1));
      if (progress.wasCanceled() || closeRequested_) {
        cancelled = true;
        ok = false;
      }
    }
    if (ok) mw.close();  // else the writer abandons its temporary file: nothing under path
  } catch (const std::exception& e) {
    report("Cannot write the movie", QString::fromStdString(e.what()));
    ok = false;
  }
  exporting_ = false;
  view_->setHandlesVisible(true);
  pipe.setCamera(camera);
  if (wasAuto) pipe.setAutoRange();
  else pipe.setRange(oldRange[0], oldRange[1]);
  shownSnapshot_ = nullptr;  // the movie drew other states: show this one again
  if (play_.shown >= 0) showSnapshot(play_.shown);
  else showShape();
  if (ok) status_->setText(QString("wrote %1 (%2 frames at %3 fps)").arg(path).arg(snaps.size()).arg(fps));
  else if (closeRequested_) {
    // Closed during the export: it is cancelled, said where the user still looks, and the close goes on.
    const QString said = QString("the movie export was cancelled by closing the window: %1 was not written").arg(path);
    status_->setText(said);
    std::fprintf(stderr, "ancf-gui: %s\n", said.toLocal8Bit().constData());
    QTimer::singleShot(0, this, &QWidget::close);
  } else if (cancelled) status_->setText(QString("movie export cancelled: %1 was not written").arg(path));
  return ok;
}

}  // namespace ancf::ui
