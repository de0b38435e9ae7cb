#pragma once

#include <QApplication>

namespace gratin::workbench {

/**
 * @brief The workbench's QApplication: an event that takes the engine (see EngineThread) lets
 *        the engine thread have it back once handled, and the event loop lets go of it before
 *        it sleeps; also inside a modal dialog's loop. So every event handler may read and edit the
 *        pipeline, and the engine thread evaluates between events.
 */
class Application : public QApplication {
    Q_OBJECT

public:
    Application(int& argc, char** argv);
    bool notify(QObject* receiver, QEvent* event) override;
};

}  // namespace gratin::workbench
