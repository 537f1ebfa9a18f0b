#pragma once
// Payload encoders and decoders of the .telarrec chunks (see RecordingFormat.h), shared by
// RecordingWriter and RecordingReader. Decoders never trust a count: every count is
// checked against the bytes left in the payload before anything is allocated.
#include "RecordingInfo.h"
#include "runner/FrameSnapshot.h"
#include "util/Result.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace telar::RecordingCodec {

QByteArray encodeMeta(const RecordingInfo& info);
Status decodeMeta(const QByteArray& payload, RecordingInfo* info);

QByteArray encodeTopology(const RecordingInfo& info);
/// Checks triangle indices against vertex counts and UVs against vertices.
Status decodeTopology(const QByteArray& payload, RecordingInfo* info);

QByteArray encodeActions(const std::vector<RecordedAction>& actions);
/// Appends the `count` actions to *out.
Status decodeActions(const QByteArray& payload, std::uint32_t count,
                     std::vector<RecordedAction>* out);

QByteArray encodeDrags(const std::vector<RecordedDrag>& drags);
/// Appends the `count` drag events to *out (an unknown kind or a non-finite number is refused).
Status decodeDrags(const QByteArray& payload, std::uint32_t count, std::vector<RecordedDrag>* out);

/// Appends one frame. The frame must match the topology (checkFrame first).
void encodeFrame(const RecordingInfo& info, const FrameSnapshot& f, QByteArray* out);
/// Empty if the frame fits the topology, else why not.
QString checkFrame(const RecordingInfo& info, const FrameSnapshot& f);
/// True if the frame's CRC matches (p points at info.frameSize() bytes).
bool frameIntact(const RecordingInfo& info, const char* p);
/// Decodes info.frameSize() bytes at p. Normals are computed from the triangles when asked.
void decodeFrame(const RecordingInfo& info, const char* p, FrameSnapshot* f, bool normals);

/// Area-weighted vertex normals (seed §3.3: the average of the adjacent faces' normals).
void computeNormals(const RecordingInfo::Cloth& c, const std::vector<float>& positions,
                    std::vector<float>* normals);

} // namespace telar::RecordingCodec
