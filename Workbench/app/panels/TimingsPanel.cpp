#include "panels/TimingsPanel.h"

#include <QHeaderView>

#include "document/Document.h"
#include "gratin/engine/gl/TextureMemory.h"

namespace gratin::workbench {

namespace {

/** An item that sorts by its number, not its text. */
class NumberItem : public QTableWidgetItem {
public:
    explicit NumberItem(double value, int decimals = 3)
        : QTableWidgetItem(QString::number(value, 'f', decimals)) {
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
    // The medians first: two identical shaders showed 7.17 and 0.04 ms in their last runs.
    setColumnCount(7);
    const QString median = tr("median of the last %1 runs").arg(gl::NodeTimer::kRecent);
    setHorizontalHeaderLabels({tr("Node"), tr("Type"), tr("GPU ms"), tr("GPU last"), tr("CPU ms"),
                               tr("CPU last"), tr("Outputs MiB")});
    for (int column : {2, 4}) horizontalHeaderItem(column)->setToolTip(median);
    for (int column : {3, 5}) horizontalHeaderItem(column)->setToolTip(tr("the last run"));
    horizontalHeaderItem(6)->setToolTip(tr("texture memory of the node's outputs"));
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
    double gpu = 0, cpu = 0, mib = 0;
    for (NodeId id : graph.nodeIds()) {
        const auto t = m_doc.timer().timing(id);
        if (!t) continue;
        const int row = rowCount();
        insertRow(row);
        setItem(row, 0, new QTableWidgetItem(QString::fromStdString(graph.node(id).name())));
        setItem(row, 1,
                new QTableWidgetItem(QString::fromStdString(graph.node(id).typeInfo().name)));
        setItem(row, 2, new NumberItem(t->gpuMedianMilliseconds));
        setItem(row, 3, new NumberItem(t->gpuMilliseconds));
        setItem(row, 4, new NumberItem(t->cpuMedianMilliseconds));
        setItem(row, 5, new NumberItem(t->cpuMilliseconds));
        const double outputsMib = double(t->outputBytes) / (1 << 20);
        setItem(row, 6, new NumberItem(outputsMib, 1));
        gpu += t->gpuMedianMilliseconds;
        cpu += t->cpuMedianMilliseconds;
        mib += outputsMib;
    }
    setSortingEnabled(true);
    setToolTip(tr("Each node's median of its last %1 runs: %2 ms GPU, %3 ms CPU in all; "
                  "outputs: %4 MiB of textures, %5 MiB held by the engine in all")
                   .arg(gl::NodeTimer::kRecent)
                   .arg(gpu, 0, 'f', 3)
                   .arg(cpu, 0, 'f', 3)
                   .arg(mib, 0, 'f', 1)
                   .arg(double(gl::liveTextureBytes()) / (1 << 20), 0, 'f', 1));
}

}  // namespace gratin::workbench
