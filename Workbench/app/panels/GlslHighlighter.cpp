#include "panels/GlslHighlighter.h"

namespace gratin::workbench {

namespace {

QTextCharFormat coloured(QColor colour, bool bold = false) {
    QTextCharFormat f;
    f.setForeground(colour);
    if (bold) f.setFontWeight(QFont::Bold);
    return f;
}

QRegularExpression words(const QStringList& list) {
    return QRegularExpression("\\b(" + list.join('|') + ")\\b");
}

}  // namespace

GlslHighlighter::GlslHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
    const QStringList keywords{"if",     "else",          "for",      "while",   "do",
                               "return", "break",         "continue", "discard", "switch",
                               "case",   "default",       "const",    "in",      "out",
                               "inout",  "uniform",       "layout",   "struct",  "flat",
                               "smooth", "noperspective", "true",     "false",   "precision",
                               "highp",  "mediump",       "lowp"};
    const QStringList types{
        "void",      "bool",      "int",         "uint",    "float",         "double", "vec2",
        "vec3",      "vec4",      "ivec2",       "ivec3",   "ivec4",         "uvec2",  "uvec3",
        "uvec4",     "bvec2",     "bvec3",       "bvec4",   "mat2",          "mat3",   "mat4",
        "sampler2D", "sampler3D", "samplerCube", "image2D", "sampler2DArray"};
    const QStringList builtins{
        "texture", "textureLod", "texelFetch", "textureSize", "textureQueryLevels",
        "mix",     "clamp",      "smoothstep", "step",        "min",
        "max",     "abs",        "sign",       "floor",       "ceil",
        "fract",   "mod",        "pow",        "exp",         "exp2",
        "log",     "log2",       "sqrt",       "inversesqrt", "sin",
        "cos",     "tan",        "asin",       "acos",        "atan",
        "dot",     "cross",      "normalize",  "length",      "distance",
        "reflect", "refract",    "transpose",  "inverse",     "dFdx",
        "dFdy",    "fwidth",     "EmitVertex", "EndPrimitive"};
    m_rules.append({words(keywords), coloured(QColor(200, 120, 220), true)});
    m_rules.append({words(types), coloured(QColor(110, 180, 250))});
    m_rules.append({words(builtins), coloured(QColor(230, 200, 110))});
    m_rules.append({QRegularExpression("\\bgl_\\w+\\b"), coloured(QColor(230, 150, 90))});
    m_rules.append(
        {QRegularExpression("\\b[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?[fuU]?\\b|\\.[0-9]+\\b"),
         coloured(QColor(150, 220, 150))});
    m_rules.append({QRegularExpression("^\\s*#.*$"), coloured(QColor(180, 180, 120))});
    m_comment = coloured(QColor(120, 130, 140));
    m_rules.append({QRegularExpression("//[^\n]*"), m_comment});
}

void GlslHighlighter::highlightBlock(const QString& text) {
    for (const Rule& rule : m_rules)
        for (auto it = rule.pattern.globalMatch(text); it.hasNext();) {
            const auto m = it.next();
            setFormat(int(m.capturedStart()), int(m.capturedLength()), rule.format);
        }
    // Block comments may span lines: state 1 means "inside a comment at the end of the line".
    setCurrentBlockState(0);
    qsizetype start = previousBlockState() == 1 ? 0 : text.indexOf("/*");
    while (start >= 0) {
        const qsizetype end = text.indexOf("*/", start);
        qsizetype length;
        if (end < 0) {
            setCurrentBlockState(1);
            length = text.length() - start;
        } else {
            length = end - start + 2;
        }
        setFormat(int(start), int(length), m_comment);
        start = text.indexOf("/*", start + length);
    }
}

}  // namespace gratin::workbench
