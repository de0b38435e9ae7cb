#pragma once

#include <QTableWidget>

namespace gratin::workbench {

class Document;

/** @brief Per-node frame timings (GPU time from timer queries, CPU time of apply()) in a table
 *         sortable by any column, with the pipeline's total. */
class TimingsPanel : public QTableWidget {
    Q_OBJECT

public:
    explicit TimingsPanel(Document& doc, QWidget* parent = nullptr);

private:
    void refresh();
    Document& m_doc;
};

}  // namespace gratin::workbench
