// The GUI's handles (see HandleOverlay.hpp).
#include "HandleOverlay.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace ancf::render {

namespace {

// The arrows' colors (SurfacePipeline), a little lighter for the tips; the node handles dark.
const unsigned char kColor[4][3] = {{40, 40, 40}, {230, 40, 40}, {30, 170, 30}, {40, 80, 235}};
const unsigned char kFixed[3] = {150, 150, 150};

struct PointSet {
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  vtkSmartPointer<vtkPolyDataMapper> mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();

  PointSet(float size, bool spheres) {
    points->SetDataTypeToDouble();
    colors->SetNumberOfComponents(3);
    colors->SetName("colors");
    data->SetPoints(points);
    data->GetPointData()->SetScalars(colors);
    mapper->SetInputData(data);
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetPointSize(size);
    actor->GetProperty()->SetRenderPointsAsSpheres(spheres);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
  }
  void clear() {
    points->Reset();
    colors->Reset();
  }
  void add(const Vec3& p, const unsigned char* c) {
    points->InsertNextPoint(p.data());
    colors->InsertNextTypedTuple(c);
  }
  void finish() {
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) verts->InsertNextCell(1, &i);
    data->SetVerts(verts);
    points->Modified();
    colors->Modified();
    data->Modified();
  }
};

}  // namespace

struct HandleOverlay::Impl {
  vtkSmartPointer<vtkRenderer> layer = vtkSmartPointer<vtkRenderer>::New();
  PointSet free{9, true}, fixed{7, false}, highlight{16, true}, selected{13, false}, marker{22, false};
  std::vector<HandleMark> marks;
  std::vector<int> slot;  ///< index of each mark in free or fixed
  int highlighted = -1, selectedIndex = -1;
  bool hasFixed = false;

  explicit Impl(vtkRenderer* scene) {
    layer->SetLayer(1);
    layer->InteractiveOff();
    layer->SetActiveCamera(scene->GetActiveCamera());
    layer->AddActor(fixed.actor);
    layer->AddActor(free.actor);
    layer->AddActor(selected.actor);
    layer->AddActor(highlight.actor);
    layer->AddActor(marker.actor);
    marker.finish();
    label->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
    label->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 0.86);
    label->GetTextProperty()->SetBackgroundOpacity(0.9);
    label->GetTextProperty()->SetFrame(true);
    label->GetTextProperty()->SetFrameColor(0.4, 0.4, 0.4);
    label->GetTextProperty()->SetFontSize(13);
    label->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    label->SetVisibility(false);
    layer->AddViewProp(label);
  }
  vtkSmartPointer<vtkTextActor> label = vtkSmartPointer<vtkTextActor>::New();

  void rebuild() {
    // Thousands of handles (more than 100 nodes): flat round-less points, not sphere impostors,
    // whose per-fragment shading cost a fifth of a frame on a 32 × 32 plate under llvmpipe.
    const bool many = marks.size() > 400;
    free.actor->GetProperty()->SetRenderPointsAsSpheres(!many);
    free.actor->GetProperty()->SetPointSize(many ? 6 : 9);
    free.clear();
    fixed.clear();
    slot.assign(marks.size(), -1);
    bool anyFixed = false;
    for (size_t i = 0; i < marks.size(); ++i) {
      const HandleMark& m = marks[i];
      PointSet& s = m.fixed ? fixed : free;
      slot[i] = static_cast<int>(s.points->GetNumberOfPoints());
      s.add(m.position, m.fixed ? kFixed : kColor[m.vector]);
      anyFixed |= m.fixed;
    }
    free.finish();
    fixed.finish();
    hasFixed = anyFixed;
    place(highlight, highlighted, 255, 200, 0);
    place(selected, selectedIndex, 255, 0, 200);
  }
  void place(PointSet& s, int i, unsigned char r, unsigned char g, unsigned char b) {
    s.clear();
    if (i >= 0 && i < static_cast<int>(marks.size())) {
      const unsigned char c[3] = {r, g, b};
      s.add(marks[i].position, c);
    }
    s.finish();
  }
};

HandleOverlay::HandleOverlay(vtkRenderer* scene) : impl_(std::make_unique<Impl>(scene)) {}
HandleOverlay::~HandleOverlay() = default;

vtkRenderer* HandleOverlay::renderer() { return impl_->layer; }

void HandleOverlay::set(const std::vector<HandleMark>& marks) {
  impl_->marks = marks;
  impl_->rebuild();
}

void HandleOverlay::move(int i, const Vec3& p) {
  Impl& d = *impl_;
  if (i < 0 || i >= static_cast<int>(d.marks.size())) return;
  d.marks[i].position = p;
  PointSet& s = d.marks[i].fixed ? d.fixed : d.free;
  s.points->SetPoint(d.slot[i], p.data());
  s.points->Modified();
  s.data->Modified();
  if (i == d.highlighted) d.place(d.highlight, i, 255, 200, 0);
  if (i == d.selectedIndex) d.place(d.selected, i, 255, 0, 200);
}

void HandleOverlay::setHighlight(int i) {
  impl_->highlighted = i;
  impl_->place(impl_->highlight, i, 255, 200, 0);
}

void HandleOverlay::setSelected(int i) {
  impl_->selectedIndex = i;
  impl_->place(impl_->selected, i, 255, 0, 200);
}

void HandleOverlay::setVisible(bool v) {
  for (PointSet* s : {&impl_->free, &impl_->fixed, &impl_->highlight, &impl_->selected}) s->actor->SetVisibility(v);
}

void HandleOverlay::setLabel(const std::string& text, double x, double y, bool alignRight) {
  vtkTextActor* l = impl_->label;
  l->SetVisibility(!text.empty());
  if (text.empty()) return;
  l->SetInput(text.c_str());
  if (alignRight) l->GetTextProperty()->SetJustificationToRight();
  else l->GetTextProperty()->SetJustificationToLeft();
  l->GetPositionCoordinate()->SetValue(x, y);
}

void HandleOverlay::setMarker(const Vec3* p) {
  impl_->marker.clear();
  const unsigned char red[3] = {230, 0, 0};
  if (p) impl_->marker.add(*p, red);
  impl_->marker.finish();
}

std::array<unsigned char, 3> handleColor(int vector) {
  const unsigned char* c = vector < 0 ? kFixed : kColor[vector];
  return {c[0], c[1], c[2]};
}

bool HandleOverlay::anyFixed() const { return impl_->hasFixed; }

int HandleOverlay::count() const { return static_cast<int>(impl_->marks.size()); }

}  // namespace ancf::render
