#include "panels/TimingsPanel.h"

#include <QHeaderView>

#include "document/Document.h"

namespace gratin::workbench {

namespace {

/** An item that sorts by its number, not its text. */
class NumberItem : public QTableWidgetItem {
public:
    explicit NumberItem(double value) : QTableWidgetItem(QString::number(value, 'f', 3)) {
        setData(Qt::UserRole, value);
        setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    }
    bool operator<(const QTableWidgetItem& other) const override {
        return data(Qt::UserRole).toDouble() < other.data(Qt::UserRole).toDouble();
    }
};

}  // namespace

TimingsPanel::TimingsPanel(Document& doc, QWidget* parent) : QTableWidget(parent), m_doc(doc) {
    setObjectName("timings");
    setColumnCount(4);
    setHorizontalHeaderLabels({tr("Node"), tr("Type"), tr("GPU ms"), tr("CPU ms")});
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->hide();
    setEditTriggers(NoEditTriggers);
    setSortingEnabled(true);
    sortByColumn(2, Qt::DescendingOrder);
    connect(&doc, &Document::timingsUpdated, this, &TimingsPanel::refresh);
    connect(&doc, &Document::structureChanged, this, &TimingsPanel::refresh);
}

void TimingsPanel::refresh() {
    setSortingEnabled(false);
    setRowCount(0);
    Graph& graph = m_doc.graph();
    double gpu = 0, cpu = 0;
    for (NodeId id : graph.nodeIds()) {
        const auto t = m_doc.timer().timing(id);
        if (!t) continue;
        const int row = rowCount();
        insertRow(row);
        setItem(row, 0, new QTableWidgetItem(QString::fromStdString(graph.node(id).name())));
        setItem(row, 1,
                new QTableWidgetItem(QString::fromStdString(graph.node(id).typeInfo().name)));
        setItem(row, 2, new NumberItem(t->gpuMilliseconds));
        setItem(row, 3, new NumberItem(t->cpuMilliseconds));
        gpu += t->gpuMilliseconds;
        cpu += t->cpuMilliseconds;
    }
    setSortingEnabled(true);
    setToolTip(tr("Last run of each node: %1 ms GPU, %2 ms CPU in all")
                   .arg(gpu, 0, 'f', 3)
                   .arg(cpu, 0, 'f', 3));
}

}  // namespace gratin::workbench
