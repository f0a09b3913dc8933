#pragma once

#include <QIcon>
#include <QString>

/// @file
/// The application's icons: our own small SVGs in resources/icons, compiled into the binary
/// and rendered with Qt Svg (no image-format plugin needed).

namespace asl::app {

/// The icon `resources/icons/<name>.svg` rendered at the usual sizes (16-64 px); a null icon
/// when there is no such file or it is not valid SVG.
QIcon LoadIcon(const QString& name);

}  // namespace asl::app
