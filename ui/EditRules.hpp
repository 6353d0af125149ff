// Which edits the window accepts, without a widget (so that tests reach the rules): a typed
// coordinate must be finite, of a sensible size and not fixed by a constraint (the rule the 3D
// view's drags use, freeComponents); nothing is saved into the shipped scenes folder; only a
// regular file is opened as a scene (a FIFO or a device would block the UI thread).
#pragma once
#include <optional>
#include <string>

#include "Model.hpp"

namespace ancf::ui {

/// A coordinate beyond this multiple of the model's size (positions: × the larger of the
/// largest element side and the farthest reference coordinate [m]; gradients, dimensionless: × 1)
/// is refused as absurd.
constexpr double kMaxCoordinateFactor = 1e6;

/// The reason, shown by the view and the table alike, why the shape cannot be edited while a
/// run is shown (running, paused, or a frame of a finished run).
extern const char* const kRunShownRefusal;

/// Coordinate k (0..11 within a node: r, r_x, r_y, r_z) of node n is fixed by a constraint:
/// the 3D view's rule (freeComponents), one component at a time.
bool coordinateFixed(const Model& m, int node, int k);

/// Why value v cannot be typed as coordinate k of node n (fixed by a constraint, not finite,
/// beyond kMaxCoordinateFactor × the model's size), as a sentence; nullopt: accepted.
std::optional<std::string> coordinateRefusal(const Model& m, int node, int k, double v);

/// Whether path (absolute or relative to the working folder; symlinks and ".." resolved, the
/// file need not exist) lies in the folder scenesDir or below it.
bool inShippedFolder(const std::string& path, const std::string& scenesDir);

/// Why path cannot be opened as a scene before anything reads it (not there, a folder, a FIFO,
/// a device: not a regular file, after symlinks), as a sentence; nullopt: let the loader try.
std::optional<std::string> openRefusal(const std::string& path);

}  // namespace ancf::ui
