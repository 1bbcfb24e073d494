#include "editor/add_track_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>

namespace kinema::editor {

AddTrackDialog::AddTrackDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Add track"));
    kind_ = new QComboBox(this);
    const std::pair<QString, TrackKind> kinds[] = {{tr("Translation"), TrackKind::Translation},
                                                   {tr("Rotation (quaternion)"), TrackKind::QuatRotation},
                                                   {tr("Rotation (Euler)"), TrackKind::EulerRotation},
                                                   {tr("Scale"), TrackKind::Scale},
                                                   {tr("Morph weights"), TrackKind::Weights}};
    for (const auto& [label, kind] : kinds) kind_->addItem(label, static_cast<int>(kind));
    order_ = new QComboBox(this);
    for (EulerOrder order : kAllEulerOrders)
        order_->addItem(QString::fromUtf8(toString(order).data(), static_cast<qsizetype>(toString(order).size())),
                        static_cast<int>(order));
    const auto updateOrder = [this] { order_->setEnabled(choice().kind == TrackKind::EulerRotation); };
    connect(kind_, &QComboBox::currentIndexChanged, this, updateOrder);
    updateOrder();
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Property"), kind_);
    form->addRow(tr("Euler order"), order_);
    form->addRow(buttons);
}

NewTrack AddTrackDialog::choice() const
{
    NewTrack spec;
    spec.kind = static_cast<TrackKind>(kind_->currentData().toInt());
    spec.order = static_cast<EulerOrder>(order_->currentData().toInt());
    return spec;
}

}  // namespace kinema::editor
