// gratin-workbench: the Qt6 workbench. Usage:
//   gratin-workbench [PIPELINE] [--select NODE] [--compare A,B[,C,D]]
//                    [--compare-variants NODE.PARAM=A,B,C] [--probe X,Y] [--size WxH]
//                    [--exposure EV] [--tone clamp|reinhard|aces] [--false-colour MIN,MAX]
//                    [--screenshot FILE [--screenshot-width W]]
// --screenshot renders the window once the pipeline has been evaluated, writes it as PNG and
// quits (pictures for the documentation, smoke tests).
#include <QCommandLineParser>
#include <QMessageBox>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <iostream>

#include "Application.h"
#include "MainWindow.h"
#include "document/Autosave.h"
#include "document/Document.h"
#include "document/GpuContext.h"
#include "graph/GraphScene.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/nodes/BuiltinNodes.h"
#include "viewer/ComparisonPanel.h"
#include "viewer/ViewControls.h"
#include "viewer/ViewerPanel.h"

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
    Application app(argc, argv);
    QApplication::setOrganizationName("gratin");
    QApplication::setApplicationName("workbench");
    QCommandLineParser parser;
    parser.setApplicationDescription("Gratin workbench: GPU shading pipelines as node graphs");
    parser.addHelpOption();
    parser.addPositionalArgument("pipeline", "A .gratin file to open");
    parser.addOptions(
        {{"screenshot", "Write the window to FILE (PNG) and quit.", "FILE"},
         {"compare", "Compare the outputs of nodes A,B (NODE or NODE:PORT).", "A,B"},
         {"compare-variants",
          "Compare the node with copies of it for up to three values of one parameter.",
          "NODE.PARAM=A,B,C"},
         {"screenshot-width", "Scale the screenshot to W pixels wide.", "W"},
         {"exposure", "Viewer exposure in stops.", "EV"},
         {"tone", "Viewer tone operator: clamp, reinhard or aces.", "OP"},
         {"false-colour", "Viewer false colour over MIN,MAX.", "MIN,MAX"},
         {"select", "Select NODE (its parameters, GLSL and output are shown).", "NODE"},
         {"glsl", "Show the GLSL editor (of the selected node) rather than the pipeline."},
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
        if (parser.isSet("glsl")) window.centre().setCurrentIndex(1);
        if (parser.isSet("compare-variants")) {
            const QString text = parser.value("compare-variants");
            const int dot = int(text.indexOf('.')), eq = int(text.indexOf('='));
            if (dot > 0 && eq > dot)
                window.compareVariants(text.left(dot), text.mid(dot + 1, eq - dot - 1),
                                       text.mid(eq + 1).split(',', Qt::SkipEmptyParts));
        }
        if (parser.isSet("compare")) {
            const QStringList outputs = parser.value("compare").split(',');
            window.comparison().setViewCount(int(outputs.size()));
            for (int i = 0; i < outputs.size() && i < window.comparison().selectors().size(); ++i) {
                const QStringList nodePort = outputs[i].split(':');
                window.comparison().selectors()[i]->setSource(
                    {nodePort[0], nodePort.size() > 1 ? nodePort[1].toInt() : 0});
            }
            window.showComparison();
        }
        ViewSettings view = window.viewer().settingsBar()->settings();
        view.exposure = parser.value("exposure").toFloat();
        const QString tone = parser.value("tone");
        view.toneOperator = tone == "aces"       ? ToneOperator::Aces
                            : tone == "reinhard" ? ToneOperator::Reinhard
                                                 : ToneOperator::Clamp;
        if (const QStringList range = parser.value("false-colour").split(','); range.size() == 2) {
            view.falseColour = true;
            view.rangeMin = range[0].toFloat();
            view.rangeMax = range[1].toFloat();
        }
        window.viewer().settingsBar()->setSettings(view);
        window.show();
        if (parser.isSet("probe")) {
            const QStringList xy = parser.value("probe").split(',');
            QTimer::singleShot(500, &window, [&window, xy] {
                if (xy.size() == 2)
                    window.viewer().viewer()->probeAt(
                        QPointF(xy[0].toDouble() + 0.5, xy[1].toDouble() + 0.5));
            });
        }
        if (parser.isSet("screenshot")) {
            const QString file = parser.value("screenshot");
            const int width = parser.value("screenshot-width").toInt();
            // Once the window has settled and the engine thread's frame is shown.
            auto* shoot = new QTimer(&window);
            shoot->setInterval(100);
            QTimer::singleShot(1500, shoot, qOverload<>(&QTimer::start));
            QObject::connect(shoot, &QTimer::timeout, &window, [&, shoot, file, width] {
                if (window.document().evaluationPending()) return;
                shoot->stop();
                // The screen's pixels, as the user sees them (OpenGL widgets included).
                QPixmap shot = window.screen()->grabWindow(window.winId());
                if (width > 0) shot = shot.scaledToWidth(width, Qt::SmoothTransformation);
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
