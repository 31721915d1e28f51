#pragma once
// The video container follows the output's extension (ffmpeg's convention): .mp4, .mov and .mkv
// hold H.264, .webm holds VP9 (the codecs that container is defined for). Any other extension is
// refused before any work starts.
#include <string>
#include <vector>

namespace chutesim::render {

struct VideoFormat {
  std::string extension;            // ".mp4"
  std::string muxer;                // ffmpeg's -f name
  std::vector<std::string> codec;   // ffmpeg's arguments for the video stream
};

// The format of `path`, or nullptr when its extension (case-insensitive) is none of them.
const VideoFormat* videoFormatFor(const std::string& path);
// ".mp4, .mkv, .mov or .webm", for help and errors.
std::string videoExtensions();

}  // namespace chutesim::render
