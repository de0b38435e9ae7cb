#include "Application.h"

#include <QThread>

#include "document/EngineThread.h"

namespace gratin::workbench {

Application::Application(int& argc, char** argv) : QApplication(argc, argv) {}

bool Application::notify(QObject* receiver, QEvent* event) {
    if (QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
    // What this event took is let go after it; not what was held before: an event sent from
    // inside code that holds the engine (a title changed in the middle of an edit) must not let
    // go under its feet.
    struct LetGoAfter {
        std::vector<EngineThread*> threads = EngineThread::notHeld();
        ~LetGoAfter() {
            for (EngineThread* thread : threads) thread->letGo();
        }
    } letGoAfter;
    return QApplication::notify(receiver, event);
}

}  // namespace gratin::workbench
