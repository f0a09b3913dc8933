#include "app/gui/palette_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/world_scene.h"

namespace asl::app {

PalettePanel::PalettePanel(WorldScene* scene, const QList<QAction*>& tool_actions,
                           QAction* snap_action, QWidget* parent)
    : QWidget(parent), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  auto* grid = new QGridLayout;
  grid->setSpacing(4);
  for (int i = 0; i < tool_actions.size(); ++i) {
    auto* button = new QToolButton;
    button->setDefaultAction(tool_actions[i]);
    button->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
    button->setIconSize(QSize(32, 32));
    button->setAutoRaise(true);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    button->setMinimumWidth(84);
    grid->addWidget(button, i / 2, i % 2);
  }
  layout->addLayout(grid);

  auto* form = new QFormLayout;
  grid_step_ = new QComboBox;
  grid_step_->setObjectName("grid_step");
  for (const double step : {0.05, 0.1, 0.25, 0.5, 1.0}) {
    grid_step_->addItem(QStringLiteral("%1 m").arg(step), step);
  }
  connect(grid_step_, &QComboBox::activated, this, [this](int row) {
    EditorOptions options = scene_->options();
    options.grid_step_m = grid_step_->itemData(row).toDouble();
    scene_->SetOptions(options);
  });
  form->addRow(QStringLiteral("Grid"), grid_step_);
  auto* snap = new QToolButton;
  snap->setDefaultAction(snap_action);
  snap->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  form->addRow(QString(), snap);
  layout->addLayout(form);

  auto* hint = new QLabel(QStringLiteral(
      "Drag to place: walls end to end, boxes as rectangles, bins from the centre, moving "
      "obstacles along their path. A click places the default size. Esc returns to Select."));
  hint->setWordWrap(true);
  hint->setEnabled(false);
  layout->addWidget(hint);
  layout->addStretch(1);
  SyncFromScene();
}

void PalettePanel::SyncFromScene() {
  const double step = scene_->options().grid_step_m;
  int best = 0;
  for (int i = 1; i < grid_step_->count(); ++i) {
    if (std::abs(grid_step_->itemData(i).toDouble() - step) <
        std::abs(grid_step_->itemData(best).toDouble() - step)) {
      best = i;
    }
  }
  grid_step_->setCurrentIndex(best);
}

}  // namespace asl::app
