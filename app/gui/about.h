#pragma once

#include <QString>
#include <utility>
#include <vector>

/// @file
/// What the About box says: the application's version and the versions of the libraries it
/// was built with and runs on.

namespace asl::app {

/// The application's version ("0.1.0"), from the CMake project.
QString ApplicationVersion();

/// (component, version) pairs: Active SLAM Studio, Qt (runtime and build), Eigen,
/// nlohmann-json, the world file format, the compiler and the C++ standard.
std::vector<std::pair<QString, QString>> ComponentVersions();

/// The About box's rich text: a short description and a table of ComponentVersions().
QString AboutHtml();

}  // namespace asl::app
