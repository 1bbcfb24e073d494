#pragma once
// "Add track…": which property of the active node a new track animates, and for an Euler
// rotation in which order.
#include <QDialog>

#include "editor/keying_edits.h"

class QComboBox;

namespace kinema::editor {

class AddTrackDialog : public QDialog {
    Q_OBJECT
public:
    explicit AddTrackDialog(QWidget* parent = nullptr);

    NewTrack choice() const;
    QComboBox* kindBox() const { return kind_; }
    QComboBox* orderBox() const { return order_; }

private:
    QComboBox* kind_ = nullptr;
    QComboBox* order_ = nullptr;
};

}  // namespace kinema::editor
