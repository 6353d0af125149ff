// A force drawn in the view (ForceArrow.hpp): vtkArrowSource's unit arrow along +x, placed by
// the actor's matrix (columns: the force's direction and two normals to it, times the length).
#include "ForceArrow.hpp"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "Format.hpp"

namespace ancf::ui {

ForceArrowGeometry forceArrowGeometry(const Vec3& p, const Vec3& F, double largest, double longest,
                                      const std::string& name) {
  ForceArrowGeometry g;
  g.tail = g.tip = p;
  g.force = F;
  const double f = F.norm();
  if (f > 0 && largest > 0) g.tip = p + (longest * std::min(f / largest, 1.0) / f) * F;
  g.label = name + " = " + formatNumber(f, 3) + " N";
  return g;
}

void styleForceLabel(vtkTextActor* label, double red, double green, double blue) {
  label->GetTextProperty()->SetColor(red, green, blue);
  label->GetTextProperty()->SetFontSize(14);
  label->GetTextProperty()->SetBold(true);
  label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
}

struct ForceArrow::Impl {
  vtkSmartPointer<vtkRenderer> renderer;  ///< kept alive by the arrow
  vtkNew<vtkArrowSource> arrow;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkMatrix4x4> matrix;
  vtkNew<vtkTextActor> label;
};

ForceArrow::ForceArrow(vtkRenderer* renderer, const Vec3& color) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.renderer = renderer;
  d.arrow->SetTipLength(0.25);
  d.arrow->SetTipRadius(0.07);
  d.arrow->SetShaftRadius(0.022);
  d.arrow->SetShaftResolution(16);
  d.arrow->SetTipResolution(16);
  d.mapper->SetInputConnection(d.arrow->GetOutputPort());
  d.actor->SetMapper(d.mapper);
  d.actor->GetProperty()->SetColor(color.x(), color.y(), color.z());
  d.actor->SetUserMatrix(d.matrix);
  d.actor->SetVisibility(false);
  styleForceLabel(d.label, 0.6 * color.x(), 0.6 * color.y(), 0.6 * color.z());
  d.label->SetVisibility(false);
  renderer->AddActor(d.actor);
  renderer->AddActor2D(d.label);
}

ForceArrow::~ForceArrow() {
  impl_->renderer->RemoveActor(impl_->actor);
  impl_->renderer->RemoveActor2D(impl_->label);
}

void ForceArrow::place(const ForceArrowGeometry& g) {
  geometry_ = g;
  Impl& d = *impl_;
  const Vec3 along = g.tip - g.tail;
  const double length = along.norm();
  if (length > 0) {
    // Columns: x → the force's direction, y, z → two unit normals to it; all times the length.
    const Vec3 x = along / length;
    const Vec3 helper = std::abs(x.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 y = x.cross(helper).normalized(), z = x.cross(y);
    for (int i = 0; i < 3; ++i) {
      d.matrix->SetElement(i, 0, length * x[i]);
      d.matrix->SetElement(i, 1, length * y[i]);
      d.matrix->SetElement(i, 2, length * z[i]);
      d.matrix->SetElement(i, 3, g.tail[i]);
    }
    d.actor->Modified();
  }
  d.actor->SetVisibility(length > 0);
  d.label->GetPositionCoordinate()->SetValue(g.tip.x(), g.tip.y(), g.tip.z());
  d.label->SetInput(g.label.c_str());
  d.label->SetVisibility(true);
}

vtkActor* ForceArrow::actor() const { return impl_->actor; }

vtkTextActor* ForceArrow::label() const { return impl_->label; }

}  // namespace ancf::ui
