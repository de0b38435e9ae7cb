#include "Application.h"

#include <QAbstractEventDispatcher>
#include <QThread>

#include "document/EngineThread.h"

namespace gratin::workbench {

Application::Application(int& argc, char** argv) : QApplication(argc, argv) {
    // Code outside any event (start-up) may hold the engine: the loop lets go before it sleeps.
    connect(QAbstractEventDispatcher::instance(), &QAbstractEventDispatcher::aboutToBlock, this,
            [] { EngineThread::letGoAll(); });
}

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
