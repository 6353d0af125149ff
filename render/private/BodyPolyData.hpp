// The bodies and joints of a BodySet at a state as one VTK polydata (BodyMarks.hpp): triangles
// with cell arrays `part` (0 shape, 1–3 triad a1–a3, 4 joint, 5 anchor), `body` (the body's
// index, −1 for joints and anchors) and `rgb` (unsigned char colors). Internal to render/.
#pragma once
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "BodyMarks.hpp"

namespace ancf::render {

enum class BodyPart { Shape = 0, TriadX = 1, TriadY = 2, TriadZ = 3, Joint = 4, Anchor = 5 };

/// fade in [0, 1]: the colors blended that far towards white (older states of a strobe picture);
/// triads: with the frame triads (a strobe draws them on its newest state only).
vtkSmartPointer<vtkPolyData> bodiesPolyData(const BodySet& set, const VecX& q, double fade = 0, bool triads = true);

}  // namespace ancf::render
