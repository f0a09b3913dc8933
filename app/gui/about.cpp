#include "app/gui/about.h"

#include <QtGlobal>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "sim/world_spec.h"

namespace asl::app {

QString ApplicationVersion() { return QStringLiteral(ASL_VERSION); }

std::vector<std::pair<QString, QString>> ComponentVersions() {
  std::vector<std::pair<QString, QString>> versions;
  versions.emplace_back(QStringLiteral("Active SLAM Studio"), ApplicationVersion());
  versions.emplace_back(QStringLiteral("Qt"),
                        QStringLiteral("%1 (built with %2)")
                            .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR)));
  versions.emplace_back(QStringLiteral("Eigen"), QStringLiteral("%1.%2.%3")
                                                     .arg(EIGEN_WORLD_VERSION)
                                                     .arg(EIGEN_MAJOR_VERSION)
                                                     .arg(EIGEN_MINOR_VERSION));
  versions.emplace_back(QStringLiteral("nlohmann-json"), QStringLiteral("%1.%2.%3")
                                                             .arg(NLOHMANN_JSON_VERSION_MAJOR)
                                                             .arg(NLOHMANN_JSON_VERSION_MINOR)
                                                             .arg(NLOHMANN_JSON_VERSION_PATCH));
  versions.emplace_back(QStringLiteral("World file format"),
                        QString::number(sim::WorldSpec::kFormatVersion));
#if defined(__clang__)
  versions.emplace_back(QStringLiteral("Compiler"), QStringLiteral("Clang " __clang_version__));
#elif defined(__GNUC__)
  versions.emplace_back(QStringLiteral("Compiler"), QStringLiteral("GCC " __VERSION__));
#endif
  versions.emplace_back(QStringLiteral("C++ standard"), QString::number(__cplusplus));
  return versions;
}

QString AboutHtml() {
  QString html =
      QStringLiteral(
          "<h3>Active SLAM Studio %1</h3>"
          "<p>A simulated Turtlebot2 learns to explore rooms from its camera (RPPO), maps them "
          "with "
          "a GMapping-style particle filter and carries what it learned into harder worlds.</p>"
          "<table>")
          .arg(ApplicationVersion());
  for (const auto& [component, version] : ComponentVersions()) {
    html += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;%2</td></tr>")
                .arg(component.toHtmlEscaped(), version.toHtmlEscaped());
  }
  html += QStringLiteral("</table>");
  return html;
}

}  // namespace asl::app
