#include "graph/NodeLibraryPanel.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QMimeData>
#include <QPushButton>
#include <QSplitter>
#include <QTextBrowser>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "graph/GraphView.h"
#include "graph/NodeTypeSearch.h"
#include "gratin/engine/core/NodeRegistry.h"

namespace gratin::workbench {

namespace {

constexpr int kIdRole = Qt::UserRole;
constexpr int kVersionRole = Qt::UserRole + 1;

/** A tree whose type items drag as kNodeTypeMime. */
class NodeTypeTree : public QTreeWidget {
protected:
    QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override {
        if (items.isEmpty() || items.front()->data(0, kIdRole).isNull()) return nullptr;
        auto* mime = new QMimeData;
        const QTreeWidgetItem* item = items.front();
        mime->setData(kNodeTypeMime, (item->data(0, kIdRole).toString() + "\n" +
                                      QString::number(item->data(0, kVersionRole).toInt()))
                                         .toUtf8());
        return mime;
    }
};

}  // namespace

NodeLibraryPanel::NodeLibraryPanel(QWidget* parent)
    : QWidget(parent), m_search(new QLineEdit), m_tree(new NodeTypeTree), m_help(new QTextBrowser) {
    m_search->setPlaceholderText(tr("Search node types"));
    m_search->setClearButtonEnabled(true);
    m_tree->setHeaderHidden(true);
    m_tree->setDragEnabled(true);
    m_tree->setDragDropMode(QAbstractItemView::DragOnly);
    m_tree->setObjectName("nodeTree");
    auto* reload = new QPushButton(tr("Reload library"));
    reload->setToolTip(tr("Re-read node files and plugins from the node directories"));
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(m_tree);
    splitter->addWidget(m_help);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_search);
    layout->addWidget(splitter);
    layout->addWidget(reload);
    connect(m_search, &QLineEdit::textChanged, this, &NodeLibraryPanel::setFilter);
    connect(reload, &QPushButton::clicked, this, &NodeLibraryPanel::reloadRequested);
    connect(m_tree, &QTreeWidget::currentItemChanged, this,
            [this](QTreeWidgetItem* item) { showHelp(item); });
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        if (!item->data(0, kIdRole).isNull())
            emit addRequested(item->data(0, kIdRole).toString().toStdString(),
                              item->data(0, kVersionRole).toInt());
    });
}

void NodeLibraryPanel::setRegistry(const NodeRegistry& registry) {
    m_registry = &registry;
    m_tree->clear();
    QHash<QString, QTreeWidgetItem*> folders;
    auto folder = [&](const QString& path) -> QTreeWidgetItem* {
        QTreeWidgetItem* parent = nullptr;
        QString sofar;
        for (const QString& part : path.split('/', Qt::SkipEmptyParts)) {
            sofar += part + "/";
            QTreeWidgetItem*& item = folders[sofar];
            if (!item) {
                item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(m_tree);
                item->setText(0, part);
                item->setFlags(Qt::ItemIsEnabled);
                QFont bold = item->font(0);
                bold.setBold(true);
                item->setFont(0, bold);
            }
            parent = item;
        }
        return parent;
    };
    for (const NodeHandle* h : registry.handles()) {
        const NodeTypeInfo& info = h->info();
        if (info.id == "gratin.group.input" || info.id == "gratin.group.output") continue;
        QTreeWidgetItem* parent = folder(QString::fromStdString(info.path));
        auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(m_tree);
        QString label = QString::fromStdString(info.name);
        if (registry.versions(info.id).size() > 1) label += QString(" (v%1)").arg(info.version);
        item->setText(0, label);
        item->setToolTip(0, QString::fromStdString(info.description));
        item->setData(0, kIdRole, QString::fromStdString(info.id));
        item->setData(0, kVersionRole, info.version);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    }
    m_tree->sortItems(0, Qt::AscendingOrder);
    m_tree->expandAll();
    setFilter(m_search->text());
}

QTreeWidgetItem* NodeLibraryPanel::itemOf(const QString& id, int version) const {
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        if ((*it)->data(0, kIdRole).toString() == id &&
            (*it)->data(0, kVersionRole).toInt() == version)
            return *it;
    return nullptr;
}

void NodeLibraryPanel::setFilter(const QString& text) {
    if (m_search->text() != text) m_search->setText(text);
    // Leaves first, then folders: a folder is shown when one of its children is.
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it) {
        QTreeWidgetItem* item = *it;
        if (item->data(0, kIdRole).isNull()) continue;
        const QString haystack =
            item->text(0) + " " + item->data(0, kIdRole).toString() + " " + item->toolTip(0);
        QString path;
        for (QTreeWidgetItem* p = item->parent(); p; p = p->parent()) path += p->text(0) + " ";
        item->setHidden(nodeTypeMatch(text, haystack + " " + path) < 0);
    }
    std::function<bool(QTreeWidgetItem*)> anyVisible = [&](QTreeWidgetItem* folder) {
        bool visible = false;
        for (int i = 0; i < folder->childCount(); ++i) {
            QTreeWidgetItem* child = folder->child(i);
            if (child->data(0, kIdRole).isNull()) child->setHidden(!anyVisible(child));
            visible = visible || !child->isHidden();
        }
        return visible;
    };
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* top = m_tree->topLevelItem(i);
        if (top->data(0, kIdRole).isNull()) top->setHidden(!anyVisible(top));
    }
}

void NodeLibraryPanel::showHelp(QTreeWidgetItem* item) {
    if (!item || item->data(0, kIdRole).isNull() || !m_registry) {
        m_help->clear();
        return;
    }
    const NodeHandle* h = m_registry->find(item->data(0, kIdRole).toString().toStdString(),
                                           item->data(0, kVersionRole).toInt());
    if (!h) return;
    const NodeTypeInfo& info = h->info();
    auto join = [](const std::vector<std::string>& names) {
        QStringList out;
        for (const auto& n : names) out << QString::fromStdString(n);
        return out.isEmpty() ? QObject::tr("none") : out.join(", ");
    };
    QString html = QString("<b>%1</b> <small>%2 v%3</small><p>%4</p>")
                       .arg(QString::fromStdString(info.name).toHtmlEscaped(),
                            QString::fromStdString(info.id).toHtmlEscaped())
                       .arg(info.version)
                       .arg(QString::fromStdString(info.description).toHtmlEscaped());
    html += tr("<p><i>Inputs:</i> %1<br><i>Outputs:</i> %2</p>")
                .arg(join(info.inputs).toHtmlEscaped(), join(info.outputs).toHtmlEscaped());
    if (!info.help.empty())
        html += "<p>" + QString::fromStdString(info.help).toHtmlEscaped().replace("\n", "<br>") +
                "</p>";
    if (!info.library.empty())
        html += tr("<p><small>from %1</small></p>")
                    .arg(QString::fromStdString(info.library).toHtmlEscaped());
    m_help->setHtml(html);
}

}  // namespace gratin::workbench
