#include "editor/number_field.h"

#include <QLocale>

#include <cmath>

namespace kinema::editor {

namespace {
QString shortest(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }
}  // namespace

NumberField::NumberField(QWidget* parent) : QLineEdit(parent)
{
    setText(shortest(value_));
    connect(this, &QLineEdit::editingFinished, this, &NumberField::commit);
}

void NumberField::setValue(double value)
{
    if (isModified() && hasFocus()) return;  // the user's typing wins until committed
    value_ = value;
    const QString text = shortest(value);
    if (this->text() != text) setText(text);
}

void NumberField::commit()
{
    setModified(false);
    bool ok = false;
    const double v = text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        setText(shortest(value_));
        return;
    }
    if (v == value_) return;
    emit edited(v);
}

}  // namespace kinema::editor
