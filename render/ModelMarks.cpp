// Node labels, constraint and load symbols (see ModelMarks.hpp).
#include "ModelMarks.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkLabeledDataMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <set>

#include "MidSurface.hpp"

namespace ancf::render {

std::vector<ConstraintMark> constraintMarks(const Model& m) {
  constexpr int kClamped = 3 * kComponents;  // the coordinates of r, r_x, r_y
  std::vector<int> fixed(m.mesh.nodeCount(), 0), clamp(m.mesh.nodeCount(), 0);
  for (const PrescribedCoordinate& p : m.prescribed) {
    ++fixed.at(nodeOf(p.dof));
    if (vectorOf(p.dof) <= toInt(NodalVector::r_y)) ++clamp.at(nodeOf(p.dof));
  }
  std::vector<ConstraintMark> out;
  for (int n = 0; n < m.mesh.nodeCount(); ++n)
    if (fixed[n] > 0) out.push_back({n, clamp[n] == kClamped});
  return out;
}

double markScale(const Model& m) {
  const int n = m.mesh.nodeCount();
  if (n == 0) return 1;
  Vec3 lo = m.mesh.nodes[0].head<3>(), hi = lo;
  for (const NodalCoordinates& c : m.mesh.nodes) {
    lo = lo.cwiseMin(Vec3(c.head<3>()));
    hi = hi.cwiseMax(Vec3(c.head<3>()));
  }
  const double s = std::max(m.mesh.lengthScale(), (hi - lo).norm() / 8);
  return s > 0 ? s : 1;
}

std::string nodeLabel(const Model& m, int node) {
  if (m.mesh.elementCount() == 1) {
    const auto& nodes = m.mesh.elements[0].nodes;
    for (int k = 0; k < 4; ++k)
      if (nodes[k] == node) return kElementNodeNames[k];
  }
  return std::to_string(node);
}

namespace {

/// At most one element per cell of an 8 × 8 × 8 grid over the elements' reference centres: a
/// sign of the pressure spread over the loaded area (64 arrows on a flat plate), not a field.
std::vector<int> spreadOut(const Model& m, const std::vector<int>& elements) {
  if (elements.size() <= 64) return elements;
  std::vector<Vec3> c;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int el : elements) {
    c.push_back(fundamentalForm(m.mesh.elements.at(el).size, m.mesh.referenceOf(el), 0.5, 0.5).r);
    lo = lo.cwiseMin(c.back());
    hi = hi.cwiseMax(c.back());
  }
  std::vector<int> out;
  std::set<std::array<int, 3>> taken;
  for (size_t i = 0; i < elements.size(); ++i) {
    std::array<int, 3> cell{};
    for (int k = 0; k < 3; ++k)
      cell[k] = hi[k] > lo[k] ? std::min(7, static_cast<int>(8 * (c[i][k] - lo[k]) / (hi[k] - lo[k]))) : 0;
    if (taken.insert(cell).second) out.push_back(elements[i]);
  }
  return out;
}

}  // namespace

std::vector<Load> drawnLoads(const Model& m) {
  std::vector<Load> out = m.loads;
  for (Load& l : out)
    if (l.kind == Load::Kind::Pressure) l.elements = spreadOut(m, l.elements);
  return out;
}

std::vector<LoadArrow> loadArrows(const Model& m, const VecX& e) { return loadArrows(m, drawnLoads(m), e); }

std::vector<LoadArrow> loadArrows(const Model& m, const std::vector<Load>& loads, const VecX& e) {
  using Kind = LoadArrow::Kind;
  std::vector<LoadArrow> out;
  const double h = markScale(m);
  double biggest = 0, biggestMoment = 0;  // of the point and line loads, of the moments: one scale each
  for (const Load& l : loads) {
    if (l.kind == Load::Kind::Point || l.kind == Load::Kind::Line) biggest = std::max(biggest, l.vector.norm());
    if (l.kind == Load::Kind::Moment) biggestMoment = std::max(biggestMoment, l.vector.norm());
  }
  auto add = [&](const Vec3& at, const Vec3& along, Kind kind) { out.push_back({at - along, at, kind}); };
  static const double edgeXi[4] = {0.5, 1, 0.5, 0}, edgeEta[4] = {0, 0.5, 1, 0.5};
  for (const Load& l : loads) {
    if ((l.kind == Load::Kind::Point || l.kind == Load::Kind::Line) && biggest > 0 && l.vector.norm() > 0) {
      const Vec3 along = 0.6 * h * l.vector / biggest;
      if (l.kind == Load::Kind::Point) add(materialPosition(m, e, l.element, l.xi, l.eta, 0), along, Kind::Force);
      else add(materialPosition(m, e, l.element, edgeXi[l.edge & 3], edgeEta[l.edge & 3], 0), along, Kind::Force);
    } else if (l.kind == Load::Kind::Pressure && l.pressure != 0) {
      for (int el : l.elements) {
        const auto& size = m.mesh.elements.at(el).size;
        // The fixed direction n0 is that of the reference; a follower pressure acts on the current normal.
        const FundamentalForm f = fundamentalForm(size, m.mesh.gather(el, e), 0.5, 0.5);
        const FundamentalForm f0 = fundamentalForm(size, m.mesh.referenceOf(el), 0.5, 0.5);
        Vec3 n = l.follower ? f.rx.cross(f.ry) : f0.rx.cross(f0.ry);
        if (!(n.norm() > 0)) continue;
        n.normalize();
        add(f.r, 0.5 * h * (l.pressure > 0 ? n : Vec3(-n)), l.follower ? Kind::FollowerPressure : Kind::Pressure);
      }
    } else if (l.kind == Load::Kind::Gravity && l.vector.norm() > 0) {
      Vec3 c = Vec3::Zero();  // the centre of the nodes, where g starts
      const int nodes = m.mesh.nodeCount();
      for (int n = 0; n < nodes; ++n) c += e.segment<3>(positionIndex(n));
      c /= nodes;
      out.push_back({c, c + 0.8 * h * l.vector.normalized(), Kind::Gravity});
    } else if (l.kind == Load::Kind::Moment && biggestMoment > 0 && l.vector.norm() > 0) {
      const Vec3 at = materialPosition(m, e, l.element, edgeXi[l.edge & 3], edgeEta[l.edge & 3], 0);
      out.push_back({at, at + 0.6 * h * l.vector / biggestMoment, Kind::Moment, true});
    }
  }
  return out;
}

namespace {

vtkSmartPointer<vtkActor> glyphActor(vtkAlgorithmOutput* source, vtkSmartPointer<vtkGlyph3D>& glyph, const double rgb[3]) {
  glyph = vtkSmartPointer<vtkGlyph3D>::New();
  glyph->SetSourceConnection(source);
  glyph->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(glyph->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->SetVisibility(false);
  return actor;
}

}  // namespace

struct ModelMarks::Impl {
  const Model& model;
  std::vector<ConstraintMark> marks;
  std::vector<Load> loads;          ///< drawnLoads(model), once
  static constexpr int kKinds = 5;  ///< one glyph and actor per LoadArrow::Kind
  vtkSmartPointer<vtkGlyph3D> clampGlyph, pinGlyph, loadGlyph[kKinds];
  vtkSmartPointer<vtkActor> clampActor, pinActor, loadActor[kKinds];
  vtkSmartPointer<vtkLabeledDataMapper> labelMapper;
  vtkSmartPointer<vtkActor2D> labelActor;
  vtkSmartPointer<vtkStringArray> labelText;
  bool labelsOn = false, constraintsOn = false, loadsOn = false;
  // What was placed last: a drag moves one node, and the glyphs of marks that did not move are
  // not rebuilt (the constrained nodes rarely move; the load arrows of far elements never).
  std::vector<double> placedConstraints;
  std::vector<LoadArrow> placedLoads;
  bool loadsPlaced = false;

  Impl(const Model& m, vtkRenderer* r) : model(m), marks(constraintMarks(m)), loads(drawnLoads(m)) {
    const double h = markScale(m);
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(0.09 * h);
    cube->SetYLength(0.09 * h);
    cube->SetZLength(0.09 * h);
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetRadius(0.05 * h);
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    const double slate[3] = {0.25, 0.27, 0.32}, load[3] = {0.95, 0.45, 0.0}, pressure[3] = {0.75, 0.1, 0.75},
                 follower[3] = {0.55, 0.0, 0.55}, gravity[3] = {0.0, 0.5, 0.5}, moment[3] = {0.15, 0.3, 0.9};
    clampActor = glyphActor(cube->GetOutputPort(), clampGlyph, slate);
    pinActor = glyphActor(sphere->GetOutputPort(), pinGlyph, slate);
    for (auto* g : {clampGlyph.Get(), pinGlyph.Get()}) g->ScalingOff();
    auto arrow = vtkSmartPointer<vtkArrowSource>::New();
    arrow->SetTipLength(0.3);
    arrow->SetTipRadius(0.08);
    arrow->SetShaftRadius(0.025);
    const double* colors[kKinds] = {load, pressure, follower, gravity, moment};
    for (int k = 0; k < kKinds; ++k) {
      loadActor[k] = glyphActor(arrow->GetOutputPort(), loadGlyph[k], colors[k]);
      loadGlyph[k]->SetVectorModeToUseVector();
      loadGlyph[k]->SetScaleModeToScaleByVector();
      loadGlyph[k]->OrientOn();
    }
    r->AddActor(clampActor);
    r->AddActor(pinActor);
    for (auto& a : loadActor) r->AddActor(a);

    labelText = vtkSmartPointer<vtkStringArray>::New();
    labelText->SetName("label");
    for (int n = 0; n < m.mesh.nodeCount(); ++n) labelText->InsertNextValue(nodeLabel(m, n));
    labelMapper = vtkSmartPointer<vtkLabeledDataMapper>::New();
    labelMapper->SetLabelModeToLabelFieldData();
    labelMapper->SetFieldDataName("label");
    labelMapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
    vtkTextProperty* tp = labelMapper->GetLabelTextProperty();
    tp->SetColor(0.05, 0.05, 0.05);
    tp->SetFontSize(m.mesh.elementCount() == 1 ? 20 : 13);
    tp->BoldOn();
    tp->ShadowOff();
    tp->ItalicOff();
    tp->SetBackgroundColor(1, 1, 1);
    tp->SetBackgroundOpacity(0.6);
    labelActor = vtkSmartPointer<vtkActor2D>::New();
    labelActor->SetMapper(labelMapper);
    labelActor->SetVisibility(false);
    r->AddActor2D(labelActor);
  }

  void place(const VecX& e) {
    const int nodes = model.mesh.nodeCount();
    if (labelsOn) {
      auto pts = vtkSmartPointer<vtkPoints>::New();
      for (int n = 0; n < nodes; ++n)
        pts->InsertNextPoint(e[positionIndex(n, 0)], e[positionIndex(n, 1)], e[positionIndex(n, 2)]);
      auto pd = vtkSmartPointer<vtkPolyData>::New();
      pd->SetPoints(pts);
      pd->GetPointData()->AddArray(labelText);
      labelMapper->SetInputData(pd);
    }
    std::vector<double> at;
    if (constraintsOn) {
      for (const ConstraintMark& c : marks)
        for (int k = 0; k < kComponents; ++k) at.push_back(e[positionIndex(c.node, k)]);
    }
    if (constraintsOn && at != placedConstraints) {
      placedConstraints = at;
      auto clamps = vtkSmartPointer<vtkPoints>::New(), pins = vtkSmartPointer<vtkPoints>::New();
      for (const ConstraintMark& c : marks)
        (c.clamped ? clamps : pins)
            ->InsertNextPoint(e[positionIndex(c.node, 0)], e[positionIndex(c.node, 1)], e[positionIndex(c.node, 2)]);
      for (auto [glyph, pts] : {std::pair{clampGlyph, clamps}, std::pair{pinGlyph, pins}}) {
        auto pd = vtkSmartPointer<vtkPolyData>::New();
        pd->SetPoints(pts);
        glyph->SetInputData(pd);
      }
    }
    std::vector<LoadArrow> arrows;
    if (loadsOn) arrows = loadArrows(model, loads, e);
    auto same = [](const std::vector<LoadArrow>& a, const std::vector<LoadArrow>& b) {
      if (a.size() != b.size()) return false;
      for (size_t i = 0; i < a.size(); ++i)
        if (a[i].tail != b[i].tail || a[i].tip != b[i].tip) return false;
      return true;
    };
    if (loadsOn && !(loadsPlaced && same(arrows, placedLoads))) {
      placedLoads = arrows;
      loadsPlaced = true;
      vtkSmartPointer<vtkPoints> pts[kKinds];
      vtkSmartPointer<vtkDoubleArray> vec[kKinds];
      for (int k = 0; k < kKinds; ++k) {
        pts[k] = vtkSmartPointer<vtkPoints>::New();
        vec[k] = vtkSmartPointer<vtkDoubleArray>::New();
        vec[k]->SetNumberOfComponents(3);
        vec[k]->SetName("along");
      }
      for (const LoadArrow& a : arrows) {
        const int k = static_cast<int>(a.kind);
        const Vec3 d = a.tip - a.tail;
        pts[k]->InsertNextPoint(a.tail.data());
        vec[k]->InsertNextTuple(d.data());
        if (a.doubleHead) {
          const Vec3 d2 = 0.78 * d;
          pts[k]->InsertNextPoint(a.tail.data());
          vec[k]->InsertNextTuple(d2.data());
        }
      }
      for (int k = 0; k < kKinds; ++k) {
        auto pd = vtkSmartPointer<vtkPolyData>::New();
        pd->SetPoints(pts[k]);
        pd->GetPointData()->SetVectors(vec[k]);
        loadGlyph[k]->SetInputData(pd);
      }
    }
  }
};

ModelMarks::ModelMarks(const Model& model, vtkRenderer* renderer) : impl_(std::make_unique<Impl>(model, renderer)) {}
ModelMarks::~ModelMarks() = default;

void ModelMarks::setNodeLabels(bool on) {
  impl_->labelsOn = on;
  impl_->labelActor->SetVisibility(on);
}
void ModelMarks::setConstraints(bool on) {
  impl_->constraintsOn = on;
  impl_->clampActor->SetVisibility(on);
  impl_->pinActor->SetVisibility(on);
}
void ModelMarks::setLoads(bool on) {
  impl_->loadsOn = on;
  for (auto& a : impl_->loadActor) a->SetVisibility(on);
}
bool ModelMarks::nodeLabels() const { return impl_->labelsOn; }
bool ModelMarks::constraints() const { return impl_->constraintsOn; }
bool ModelMarks::loads() const { return impl_->loadsOn; }
void ModelMarks::place(const VecX& e) { impl_->place(e); }

}  // namespace ancf::render
