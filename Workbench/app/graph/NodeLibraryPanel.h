#pragma once

#include <QWidget>

class QLineEdit;
class QTextBrowser;
class QTreeWidget;
class QTreeWidgetItem;

namespace gratin {
class NodeRegistry;
}

namespace gratin::workbench {

/**
 * @brief The node tree (paper section 2): every installed node type grouped by its library path,
 *        searchable, with its description and help; types are dragged onto the graph or added
 *        by double-click; "Reload" re-reads the node directories.
 */
class NodeLibraryPanel : public QWidget {
    Q_OBJECT

public:
    explicit NodeLibraryPanel(QWidget* parent = nullptr);
    void setRegistry(const NodeRegistry& registry);
    /** @brief Shows only the types whose name, path, id or description contain @p text. */
    void setFilter(const QString& text);
    QTreeWidget* tree() const { return m_tree; }
    /** @brief The item of a type, nullptr when not shown. */
    QTreeWidgetItem* itemOf(const QString& id, int version) const;

signals:
    void addRequested(const std::string& id, int version);
    void reloadRequested();

private:
    void showHelp(QTreeWidgetItem* item);

    QLineEdit* m_search;
    QTreeWidget* m_tree;
    QTextBrowser* m_help;
    const NodeRegistry* m_registry = nullptr;
};

}  // namespace gratin::workbench
