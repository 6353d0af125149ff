#include "VtkExport.hpp"

#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "AtomicFile.hpp"
#include "QuietVtk.hpp"
#include "BodyPolyData.hpp"
#include "SurfacePolyData.hpp"

namespace ancf::render {

namespace {

void writePolyData(vtkPolyData* pd, const std::string& path) {
  AtomicFile file(path);
  auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  w->SetFileName(file.temporaryPath().c_str());
  w->SetInputData(pd);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToNone();
  QuietVtk quiet;
  errno = 0;
  // Write() returns 1 on a full disk (VTK 9.1): the error code is what tells.
  const int ok = w->Write();
  const int err = errno;
  if (ok != 1 || w->GetErrorCode() != vtkErrorCode::NoError)
    throw std::runtime_error(vtkWriteFailure(path, w->GetErrorCode(), err));
  file.commit();
}

}  // namespace

void writeSurfaceVtp(const SampledSurface& s, const std::string& path) {
  requireFinite(s);  // nothing non-finite is written
  writePolyData(toPolyData(s), path);
}

void writeNodesVtp(const Model& m, const VecX& e, const std::string& path) { writePolyData(nodalPoints(m, e), path); }

void writeBodiesVtp(const BodySet& set, const VecX& q, const std::string& path) {
  if (!q.allFinite())
    throw NumericalError(NumericalError::Kind::NotFinite,
                         "the bodies' coordinates hold a NaN or Inf: " + path + " is not written");
  writePolyData(bodiesPolyData(set, q), path);
}

VtkSeriesWriter::VtkSeriesWriter(const Model& m, std::string dir, int sampling, double zeta)
    : m_(m), dir_(std::move(dir)), sampling_(sampling), zeta_(zeta) {
  std::filesystem::create_directories(dir_);
}

std::vector<std::string> VtkSeriesWriter::nextFiles() const {
  std::ostringstream name;
  name << std::setw(5) << std::setfill('0') << step_;
  if (!bodies_.empty())
    return {"surface_" + name.str() + ".vtp", "nodes_" + name.str() + ".vtp", "bodies_" + name.str() + ".vtp",
            "run.pvd"};
  return {"surface_" + name.str() + ".vtp", "nodes_" + name.str() + ".vtp", "run.pvd"};
}

void VtkSeriesWriter::write(const VecX& e, double t, const VecX& q) {
  std::ostringstream name;
  name << std::setw(5) << std::setfill('0') << step_;
  const std::string surf = "surface_" + name.str() + ".vtp", nodes = "nodes_" + name.str() + ".vtp";
  writeSurfaceVtp(sampleMidSurface(m_, e, sampling_, zeta_), dir_ + "/" + surf);
  writeNodesVtp(m_, e, dir_ + "/" + nodes);
  std::ostringstream ts;
  ts << std::setprecision(17) << t;
  entries_ += "    <DataSet timestep=\"" + ts.str() + "\" group=\"\" part=\"0\" file=\"" + surf + "\"/>\n";
  entries_ += "    <DataSet timestep=\"" + ts.str() + "\" group=\"\" part=\"1\" file=\"" + nodes + "\"/>\n";
  if (!bodies_.empty()) {
    const std::string bodies = "bodies_" + name.str() + ".vtp";
    writeBodiesVtp(bodies_, q, dir_ + "/" + bodies);
    entries_ += "    <DataSet timestep=\"" + ts.str() + "\" group=\"\" part=\"2\" file=\"" + bodies + "\"/>\n";
  }
  writeFileAtomically(
      collection(),
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n" +
          entries_ + "  </Collection>\n</VTKFile>\n");
  ++step_;
}

}  // namespace ancf::render
