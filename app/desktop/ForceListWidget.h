#pragma once
#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QScrollArea;
class QToolButton;

namespace telar::desktop {

class Document;
class ParamForm;

/// The Forces dock: the scene's force instances in order (the check box enables one),
/// Add (any loaded force plugin), Remove, Move up/down, and the selected force's form.
/// Every change goes through the document's undo stack.
class ForceListWidget : public QWidget {
    Q_OBJECT
public:
    explicit ForceListWidget(Document* doc, QWidget* parent = nullptr);

    int currentIndex() const;
    void setCurrentIndex(int index);
    ParamForm* form() const { return form_; }
    QListWidget* list() const { return list_; }

    /// Rebuilds the list and the current force's form (also on a language switch).
    void rebuild();

protected:
    void changeEvent(QEvent* event) override;

private:
    /// Texts of the buttons and of the Add menu, in the current language.
    void retranslateUi();
    void showForm(int index);
    void onValueChanged(const QString& path, const QVariant& value);
    void updateButtons();

    Document* doc_;
    QListWidget* list_ = nullptr;
    QToolButton* add_ = nullptr;
    QToolButton* remove_ = nullptr;
    QToolButton* up_ = nullptr;
    QToolButton* down_ = nullptr;
    QScrollArea* scroll_ = nullptr;
    ParamForm* form_ = nullptr;
    int formIndex_ = -1;
    bool rebuilding_ = false;
};

} // namespace telar::desktop
