#include "PrintableText.h"

namespace telar {
namespace {

bool isControl(char16_t c) {
    return c < 0x20 || c == 0x7f || (c >= 0x80 && c < 0xa0) || c == 0x2028 || c == 0x2029 ||
           (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069);
}

} // namespace

QString printable(const QString& s) {
    if (isPrintable(s))
        return s;
    QString out;
    out.reserve(s.size() + 8);
    for (QChar ch : s) {
        const char16_t c = ch.unicode();
        if (!isControl(c))
            out += ch;
        else if (c < 0x100)
            out += QStringLiteral("\\x%1").arg(unsigned(c), 2, 16, QLatin1Char('0'));
        else
            out += QStringLiteral("\\u%1").arg(unsigned(c), 4, 16, QLatin1Char('0'));
    }
    return out;
}

bool isPrintable(const QString& s) {
    for (QChar ch : s)
        if (isControl(ch.unicode()))
            return false;
    return true;
}

} // namespace telar
