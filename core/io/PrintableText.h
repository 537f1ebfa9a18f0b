#pragma once
// Text from files (cloth and body names, scene ids, action ids, textures) is data, not
// markup: before it is written to a terminal or into a line-based text format (OBJ) every
// control character is shown as a visible escape, so a name cannot start a new line
// ("\nmtllib /etc/passwd") or send escape sequences to the terminal.
#include <QString>

namespace telar {

/// `s` with every control character (C0, DEL, C1, line and paragraph separators, and the
/// bidirectional overrides) replaced by a visible escape: "\n" -> "\x0a", ESC -> "\x1b".
/// Other text, including non-ASCII letters, is kept.
QString printable(const QString& s);

/// True if printable(s) == s.
bool isPrintable(const QString& s);

} // namespace telar
