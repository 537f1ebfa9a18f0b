#pragma once
// Small synthetic recordings shared by the recording and export tests.
#include "recording/RecordingInfo.h"
#include "runner/FrameSnapshot.h"

#include <QByteArray>

namespace telar::test {

/// Two cloths (4x3 and 2x2 grids) and one body.
RecordingInfo sampleInfo(std::uint32_t framesPerChunk = 4);
/// Frame k of the sample: positions are a known function of (k, cloth, vertex).
FrameSnapshot sampleFrame(const RecordingInfo& info, std::uint64_t k);
/// A finished recording of `frames` frames, with an action before frame 2.
QByteArray sampleRecording(std::uint64_t frames, std::uint32_t framesPerChunk = 4);

} // namespace telar::test
