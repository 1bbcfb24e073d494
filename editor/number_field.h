#pragma once
// A line edit for one number of the document: it shows the value's shortest exact text (so
// the text reads back as the same double) and reports edited(value) only when the user
// committed (Return, focus out) a number different from the one shown. Text that is not a
// finite number is put back.
#include <QLineEdit>

namespace kinema::editor {

class NumberField : public QLineEdit {
    Q_OBJECT
public:
    explicit NumberField(QWidget* parent = nullptr);

    double value() const { return value_; }
    // Shows `value`, unless the user is typing in the field.
    void setValue(double value);

signals:
    void edited(double value);

private:
    void commit();
    double value_ = 0;
};

}  // namespace kinema::editor
