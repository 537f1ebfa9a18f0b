#pragma once
// Exports of a recording, shared by File ▸ Export Recording, `telar --export` and (through
// `telar --export`) `telar-cli export --format png|mp4`.
//
// Nothing incomplete is ever left under the final name: OBJ+PC2 goes through Exporters
// (temporary names, renamed at the end); a PNG sequence is written into `<out>.part/`
// and that folder renamed to `<out>` at the end; an MP4 is encoded by ffmpeg into
// `<out>.part` and renamed. A cancel or a failure removes the temporary files.
#include "recording/Exporters.h"

#include <QSize>
#include <QString>

#include <optional>

namespace telar {
class PluginRegistry;
class RecordingReader;
} // namespace telar

namespace telar::desktop::RecordingExport {

enum class Format { ObjPc2, Png, Mp4 };

/// "obj-pc2", "png", "mp4".
std::optional<Format> formatFromName(const QString& name);
QString formatName(Format f);
/// The ffmpeg executable on PATH (empty when not installed).
QString ffmpeg();

/// Runs one export. Progress counts frames (plus one step for encoding an MP4).
Result<Exporters::Exported> run(const RecordingReader& rec, Format format, const QString& out,
                                QSize size, const PluginRegistry& registry,
                                const Exporters::Options& opts = {});

} // namespace telar::desktop::RecordingExport
