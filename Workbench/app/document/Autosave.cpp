#include "document/Autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <algorithm>

#include "document/Document.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/io/AtomicFile.h"

namespace gratin::workbench {

namespace {

// <pid>.gratin holds the text; <pid>.origin the path of the file it belongs to.
QString originFile(const QString& autosaveFile) {
    return autosaveFile.chopped(int(QString(".gratin").size())) + ".origin";
}

bool processRuns(qint64 pid) {
    return pid > 0 && (pid == QCoreApplication::applicationPid() ||
                       QFileInfo::exists(QString("/proc/%1").arg(pid)));
}

/** The marker of a node that ran past the evaluation limit (see EvaluationWatch). */
QString runningFile(const QString& autosaveFile) {
    return autosaveFile.chopped(int(QString(".gratin").size())) + ".running";
}

/** Removes an autosave, its origin file and its marker. */
void removeFiles(const QString& autosaveFile) {
    QFile::remove(autosaveFile);
    QFile::remove(originFile(autosaveFile));
    QFile::remove(runningFile(autosaveFile));
}

}  // namespace

Autosave::Autosave(Document& doc, int intervalMs, QObject* parent)
    : QObject(parent),
      m_doc(doc),
      m_file(directory() + QString("/%1.gratin").arg(QCoreApplication::applicationPid())) {
    // Files of an earlier process that had this process id are not this session's.
    removeFiles(m_file);
    m_timer.setInterval(intervalMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);
    connect(&doc, &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified) saveNow();  // saved: the autosave is no longer needed
    });
    // New code may never end (a loop on a software renderer): the work is kept before it runs,
    // and a node that runs too long is named beside it for the recovery.
    // (Written whatever the saved state: during the edit's first run, the undo stack does not
    // count it yet.)
    connect(&doc, &Document::codeChanged, this, &Autosave::write);
    QDir().mkpath(directory());
    doc.watch().setMarkerFile(runningFile(m_file).toStdString());
    m_timer.start();
}

Autosave::~Autosave() {
    removeFiles(m_file);
}

QString Autosave::directory() {
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
           "/gratin/autosave";
}

void Autosave::saveNow() {
    if (!m_doc.isModified()) {
        removeFiles(m_file);
        return;
    }
    write();
}

void Autosave::write() {
    try {
        QDir().mkpath(directory());
        writeFileAtomically(originFile(m_file).toStdString(), m_doc.filePath().toStdString());
        writeFileAtomically(m_file.toStdString(), m_doc.text());
    } catch (const Error& e) {
        logWarning(std::string("autosave failed: ") + e.what());
    }
}

QList<Recovery> Autosave::pending() {
    QList<Recovery> out;
    const QDir dir(directory());
    for (const QFileInfo& info : dir.entryInfoList({"*.gratin"}, QDir::Files)) {
        bool isNumber = false;
        const qint64 pid = info.completeBaseName().toLongLong(&isNumber);
        if (!isNumber || processRuns(pid)) continue;
        QFile origin(originFile(info.absoluteFilePath()));
        QString originalPath;
        if (origin.open(QIODevice::ReadOnly)) originalPath = QString::fromUtf8(origin.readAll());
        out.append(
            {info.absoluteFilePath(), originalPath, info.lastModified(),
             EvaluationWatch::readMarker(runningFile(info.absoluteFilePath()).toStdString())});
    }
    std::sort(out.begin(), out.end(),
              [](const Recovery& a, const Recovery& b) { return a.savedAt > b.savedAt; });
    return out;
}

void Autosave::discard(const Recovery& recovery) {
    removeFiles(recovery.autosaveFile);
}

}  // namespace gratin::workbench
