// Streamed video encoding (libavformat / libavcodec / libswscale, FFmpeg 5.1).
//
// H.264 through libx264 when the library has it, MPEG-4 part 2 otherwise (issue 6). Every
// frame is converted (RGBA -> YUV 4:2:0), encoded and written as it comes: the video is never
// held in memory. The file is written as "<path>.partial" and renamed on finish(), so a failed
// run leaves nothing half-written; an interrupted run (Ctrl-C) calls finish() and leaves a
// complete, playable file with the frames so far.
#pragma once
#include <cstdint>
#include <string>

struct AVFormatContext;
struct AVCodecContext;
struct AVStream;
struct AVFrame;
struct AVPacket;
struct SwsContext;

namespace animat::render {

struct VideoOptions {
  std::string path;
  int width = 1280, height = 720;  // even (YUV 4:2:0)
  double fps = 30;
  // "auto" (libx264, else mpeg4), "libx264" or "mpeg4".
  std::string codec = "auto";
  // libx264: constant rate factor and preset. "veryfast" keeps a 720p stream above 40 fps on
  // two cores while overlapping with rendering (tests/bench/render_bench.cpp).
  int crf = 23;
  std::string x264_preset = "veryfast";
};

class VideoEncoder {
 public:
  // Opens the codec and the output. InputError(path, ...) if the container is unknown or the
  // file cannot be created; std::runtime_error for codec failures.
  explicit VideoEncoder(const VideoOptions& o);
  ~VideoEncoder();  // without finish(): closes and removes the partial file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Encodes one frame: width*height*4 bytes, RGBA, top row first.
  void add_frame(const std::uint8_t* rgba);
  // Flushes the encoder, writes the trailer, renames the file into place.
  void finish();

  long frames() const { return frames_; }
  const std::string& codec_name() const { return codec_name_; }
  const std::string& path() const { return opt_.path; }

 private:
  VideoOptions opt_;
  std::string partial_, codec_name_;
  AVFormatContext* fmt_ = nullptr;
  AVCodecContext* enc_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* pkt_ = nullptr;
  SwsContext* sws_ = nullptr;
  long frames_ = 0;
  bool header_written_ = false, finished_ = false;
  void open();
  void drain(bool flushing);
  void close();
};

// What a video file holds, read back through libavformat/libavcodec (every frame decoded).
struct VideoProbe {
  long frames = 0;  // decoded frames
  int width = 0, height = 0;
  std::string codec;
  double duration_s = 0;  // container duration
};
// Throws std::runtime_error naming the file if it cannot be opened or decoded.
VideoProbe probe_video(const std::string& path);

}  // namespace animat::render
