#pragma once
#include <QString>

namespace telar::desktop {

/// How the viewport draws cloths: the shaded surface (its look), its triangles' edges, its
/// particles, its springs by family, or the surface coloured by strain (strainColor()).
enum class ViewMode { Shaded, Wireframe, Particles, Springs, Strain };

/// "shaded", "wireframe", "particles", "springs", "strain" (telar --view).
QString viewModeName(ViewMode m);
/// The mode a name stands for; false for an unknown name.
bool viewModeFromName(const QString& name, ViewMode* m);

} // namespace telar::desktop
