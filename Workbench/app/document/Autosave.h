#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <optional>

#include "document/EvaluationWatch.h"

namespace gratin::workbench {

class Document;

/** @brief Unsaved work that a session which did not close properly left behind. */
struct Recovery {
    QString autosaveFile;  ///< the pipeline text as last autosaved
    QString originalPath;  ///< the file it belongs to ("" for a pipeline never saved)
    QDateTime savedAt;
    /** @brief The node that was running past the evaluation limit when the session ended. */
    std::optional<RunningNode> running;
};

/**
 * @brief Writes the modified pipeline to the autosave folder every few seconds (atomically),
 *        and removes it once the work is saved or the workbench closes. A file left by a
 *        process that no longer runs is a crash's unsaved work, offered for recovery.
 */
class Autosave : public QObject {
    Q_OBJECT

public:
    explicit Autosave(Document& doc, int intervalMs = 30000, QObject* parent = nullptr);
    ~Autosave() override;

    /** @brief $XDG_DATA_HOME/gratin/autosave (or the platform's equivalent). */
    static QString directory();
    /** @brief Files of sessions that ended without cleaning up, newest first. */
    static QList<Recovery> pending();
    /** @brief Deletes a recovery's files (recovered or declined). */
    static void discard(const Recovery& recovery);

    /** @brief Writes now if the pipeline is modified; removes the file if it is not. */
    void saveNow();
    const QString& file() const { return m_file; }

private:
    void write();

    Document& m_doc;
    QTimer m_timer;
    QString m_file;
};

}  // namespace gratin::workbench
