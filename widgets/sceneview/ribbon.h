#pragma once

#include <vector>

#include <QVector3D>

#include "widgets/sceneview/mesh.h"

namespace intentscope::widgets {

/// Appends to `mesh` a flat strip of `width` metres along `points`, turned
/// towards `viewer` (a camera-facing ribbon: OpenGL core has no wide lines).
/// Points closer together than 0.1 mm are skipped.
void appendRibbon(Mesh& mesh, const std::vector<QVector3D>& points, float width, const QVector3D& viewer);

}  // namespace intentscope::widgets
