#pragma once

#include <QApplication>

namespace gratin::workbench {

/**
 * @brief The workbench's QApplication: an event that takes the engine (see EngineThread) lets
 *        the engine thread have it back once handled, also inside a modal dialog's loop.
 *        (Without it the engine thread runs only while the event loop sleeps.) So every event
 * handler may read and edit the pipeline, and the engine thread evaluates between events.
 */
class Application : public QApplication {
    Q_OBJECT

public:
    Application(int& argc, char** argv);
    /** @brief Delivers @p event; lets go after it of what it took. */
    bool notify(QObject* receiver, QEvent* event) override;
};

}  // namespace gratin::workbench
