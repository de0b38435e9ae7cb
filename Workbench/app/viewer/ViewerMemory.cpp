#include "viewer/ViewerMemory.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QFileInfo>
#include <QSettings>
#include <QVariantMap>
#include <algorithm>
#include <vector>

namespace gratin::workbench {

namespace {

constexpr int kKeptFiles = 64;
const char* const kGroup = "viewer-by-pipeline";

/** A settings key for @p file: its absolute path hashed (paths hold '/', which keys nest on). */
QString keyOf(const QString& file) {
    const QByteArray path = QFileInfo(file).absoluteFilePath().toUtf8();
    return QString::fromLatin1(QCryptographicHash::hash(path, QCryptographicHash::Sha1).toHex());
}

}  // namespace

std::optional<ViewerState> rememberedViewerState(const QString& pipelineFile) {
    QSettings settings;
    settings.beginGroup(kGroup);
    const QVariantMap saved = settings.value(keyOf(pipelineFile)).toMap();
    if (saved.isEmpty()) return std::nullopt;
    ViewerState state;
    state.source = {saved.value("node").toString(), saved.value("port").toInt()};
    ViewSettings& s = state.settings;
    s.channel = Channel(std::clamp(saved.value("channel").toInt(), 0, int(Channel::Luminance)));
    s.toneOperator =
        ToneOperator(std::clamp(saved.value("tone").toInt(), 0, int(ToneOperator::Aces)));
    s.exposure = saved.value("exposure").toFloat();
    s.srgb = saved.value("srgb", true).toBool();
    s.gamma = saved.value("gamma", 2.2f).toFloat();
    s.falseColour = saved.value("falseColour").toBool();
    s.rangeMin = saved.value("rangeMin", 0.f).toFloat();
    s.rangeMax = saved.value("rangeMax", 1.f).toFloat();
    s.level = saved.value("level").toInt();
    return state;
}

void rememberViewerState(const QString& pipelineFile, const ViewerState& state) {
    const ViewSettings& s = state.settings;
    QSettings settings;
    settings.beginGroup(kGroup);
    settings.setValue(keyOf(pipelineFile),
                      QVariantMap{{"file", QFileInfo(pipelineFile).absoluteFilePath()},
                                  {"when", QDateTime::currentMSecsSinceEpoch()},
                                  {"node", state.source.node},
                                  {"port", state.source.port},
                                  {"channel", int(s.channel)},
                                  {"tone", int(s.toneOperator)},
                                  {"exposure", s.exposure},
                                  {"srgb", s.srgb},
                                  {"gamma", s.gamma},
                                  {"falseColour", s.falseColour},
                                  {"rangeMin", s.rangeMin},
                                  {"rangeMax", s.rangeMax},
                                  {"level", s.level}});
    // The oldest files go past kKeptFiles.
    std::vector<std::pair<qint64, QString>> byAge;
    for (const QString& key : settings.childKeys())
        byAge.emplace_back(settings.value(key).toMap().value("when").toLongLong(), key);
    std::sort(byAge.begin(), byAge.end());
    for (std::size_t i = 0; i + kKeptFiles < byAge.size(); ++i) settings.remove(byAge[i].second);
}

}  // namespace gratin::workbench
