// gratin-workbench: the Qt6 workbench. Usage:
//   gratin-workbench [PIPELINE] [--screenshot FILE [--compare] [--select NODE] [--probe X,Y]
//                    [--size WxH]]
// --screenshot renders the window once the pipeline has been evaluated, writes it as PNG and
// quits (pictures for the documentation, smoke tests).
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <iostream>

#include "Autosave.h"
#include "ComparisonPanel.h"
#include "Document.h"
#include "GpuContext.h"
#include "GraphScene.h"
#include "MainWindow.h"
#include "ViewerPanel.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/Log.h"
#include "gratin/nodes/BuiltinNodes.h"

using namespace gratin;
using namespace gratin::workbench;

namespace {

std::unique_ptr<NodeRegistry> loadTypes() {
    LibraryReport report;
    auto registry = nodes::loadNodeTypes(report);
    for (const std::string& error : report.errors) logWarning(error);
    return registry;
}

}  // namespace

int main(int argc, char** argv) {
    configureOpenGL();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("gratin");
    QApplication::setApplicationName("workbench");
    QCommandLineParser parser;
    parser.setApplicationDescription("Gratin workbench: GPU shading pipelines as node graphs");
    parser.addHelpOption();
    parser.addPositionalArgument("pipeline", "A .gratin file to open");
    parser.addOptions({{"screenshot", "Write the window to FILE (PNG) and quit.", "FILE"},
                       {"compare", "With --screenshot: show the comparison of the pipeline's results."},
                       {"select", "Select NODE (its parameters, GLSL and output are shown).", "NODE"},
                       {"probe", "Probe the viewer's texel X,Y.", "X,Y"},
                       {"size", "Window size WxH.", "WxH"}});
    parser.process(app);

    std::unique_ptr<GpuContext> gpu;
    try {
        gpu = std::make_unique<GpuContext>();
    } catch (const Error& e) {
        std::cerr << "gratin-workbench: " << e.what() << '\n';
        return 2;
    }
    int status = 0;
    {
        MainWindow window(*gpu, loadTypes);
        const QStringList files = parser.positionalArguments();
        if (!files.isEmpty() && !window.openFile(files.front()) && parser.isSet("screenshot")) {
            std::cerr << "gratin-workbench: cannot open " << files.front().toStdString() << '\n';
            return 2;
        }
        if (parser.isSet("size")) {
            const QStringList wh = parser.value("size").split('x');
            if (wh.size() == 2) window.resize(wh[0].toInt(), wh[1].toInt());
        }
        if (parser.isSet("select")) window.scene().selectNodes({parser.value("select")});
        if (parser.isSet("compare")) window.showComparison();
        window.show();
        if (parser.isSet("probe")) {
            const QStringList xy = parser.value("probe").split(',');
            QTimer::singleShot(500, &window, [&window, xy] {
                if (xy.size() == 2)
                    window.viewer().viewer()->probeAt(QPointF(xy[0].toDouble() + 0.5, xy[1].toDouble() + 0.5));
            });
        }
        if (parser.isSet("screenshot")) {
            const QString file = parser.value("screenshot");
            QTimer::singleShot(1500, &window, [&window, &status, file] {
                // The screen's pixels, as the user sees them (OpenGL widgets included).
                const QPixmap shot = window.screen()->grabWindow(window.winId());
                if (!shot.save(file, "PNG")) {
                    std::cerr << "gratin-workbench: cannot write " << file.toStdString() << '\n';
                    status = 1;
                }
                window.document().undoStack().setClean();  // nothing to ask before quitting
                QApplication::quit();
            });
        } else {
            window.offerRecovery();
        }
        const int result = QApplication::exec();
        if (status == 0) status = result;
    }
    return status;
}
