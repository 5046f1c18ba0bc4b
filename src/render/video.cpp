#include "render/video.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::render {

namespace {

std::string av_error(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

void check(int err, const std::string& what) {
  if (err < 0) throw std::runtime_error(what + ": " + av_error(err));
}

}  // namespace

VideoEncoder::VideoEncoder(const VideoOptions& o) : opt_(o), partial_(o.path + ".partial") {
  try {
    open();
  } catch (...) {
    close();
    std::remove(partial_.c_str());
    throw;
  }
}

void VideoEncoder::open() {
  const VideoOptions& o = opt_;
  if (o.width <= 0 || o.height <= 0 || o.width % 2 || o.height % 2)
    throw InputError(o.path, "video size must be positive and even, got " + std::to_string(o.width) + "x" + std::to_string(o.height));
  if (!(o.fps > 0)) throw InputError(o.path, "video frame rate must be positive");
  av_log_set_level(AV_LOG_ERROR);
  check_video_file(o.path, "video");  // the containers below take H.264 and MPEG-4 (.webm, say, would not)
  const AVOutputFormat* ofmt = av_guess_format(nullptr, o.path.c_str(), nullptr);
  if (!ofmt) throw InputError(o.path, "unknown video container (expected a name ending in .mp4, .mkv or .mov)");

  const AVCodec* codec = nullptr;
  if (o.codec == "auto" || o.codec == "libx264") codec = avcodec_find_encoder_by_name("libx264");
  if (!codec && o.codec == "libx264") throw InputError(o.path, "this FFmpeg has no libx264 encoder");
  if (!codec && (o.codec == "auto" || o.codec == "mpeg4")) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (!codec) throw InputError(o.path, "no usable video encoder (" + o.codec + "; expected auto, libx264 or mpeg4)");
  codec_name_ = codec->name;

  check(avformat_alloc_output_context2(&fmt_, ofmt, nullptr, partial_.c_str()), "avformat_alloc_output_context2");
  enc_ = avcodec_alloc_context3(codec);
  if (!enc_) throw std::runtime_error("avcodec_alloc_context3 failed");
  enc_->width = o.width;
  enc_->height = o.height;
  enc_->pix_fmt = AV_PIX_FMT_YUV420P;
  const AVRational rate = av_d2q(o.fps, 100000);
  enc_->time_base = av_inv_q(rate);
  enc_->framerate = rate;
  enc_->gop_size = std::max(1, static_cast<int>(o.fps * 2));  // a key frame every 2 s for seeking
  enc_->thread_count = 0;                                   // codec's choice
  AVDictionary* opts = nullptr;
  if (codec_name_ == "libx264") {
    av_dict_set(&opts, "preset", o.x264_preset.c_str(), 0);
    av_dict_set(&opts, "crf", std::to_string(o.crf).c_str(), 0);
    av_dict_set(&opts, "tune", "animation", 0);  // flat areas and sharp edges
  } else {
    // MPEG-4 part 2 has no CRF: a fixed quantiser of 3 looks clean on flat synthetic frames.
    enc_->flags |= AV_CODEC_FLAG_QSCALE;
    enc_->global_quality = FF_QP2LAMBDA * 3;
    enc_->max_b_frames = 0;
  }
  if (fmt_->oformat->flags & AVFMT_GLOBALHEADER) enc_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const int err = avcodec_open2(enc_, codec, &opts);
  av_dict_free(&opts);
  check(err, "cannot open the " + codec_name_ + " encoder");

  stream_ = avformat_new_stream(fmt_, nullptr);
  if (!stream_) throw std::runtime_error("avformat_new_stream failed");
  stream_->time_base = enc_->time_base;
  stream_->avg_frame_rate = rate;
  check(avcodec_parameters_from_context(stream_->codecpar, enc_), "avcodec_parameters_from_context");

  const int io = avio_open(&fmt_->pb, partial_.c_str(), AVIO_FLAG_WRITE);
  if (io < 0) throw InputError(o.path, "cannot create output file: " + av_error(io));
  // MP4/MOV are fragmented (a moof per key frame, every 2 s of video) so that a killed process
  // leaves a .partial that plays up to its last whole fragment; a finished file is renamed.
  AVDictionary* mux = nullptr;
  const std::string fmt_name = fmt_->oformat->name;
  if (fmt_name.find("mp4") != std::string::npos || fmt_name.find("mov") != std::string::npos)
    av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  av_dict_set(&mux, "flush_packets", "1", 0);  // each fragment reaches the file when it is cut
  const int header = avformat_write_header(fmt_, &mux);
  av_dict_free(&mux);
  check(header, "cannot write the video header");
  header_written_ = true;

  frame_ = av_frame_alloc();
  pkt_ = av_packet_alloc();
  if (!frame_ || !pkt_) throw std::runtime_error("out of memory for video frames");
  frame_->format = enc_->pix_fmt;
  frame_->width = o.width;
  frame_->height = o.height;
  check(av_frame_get_buffer(frame_, 0), "av_frame_get_buffer");
  // Same size, so no scaling: the flag only picks the chroma filter.
  sws_ = sws_getContext(o.width, o.height, AV_PIX_FMT_RGBA, o.width, o.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                        nullptr, nullptr);
  if (!sws_) throw std::runtime_error("sws_getContext RGBA -> YUV420P failed");
}

VideoEncoder::~VideoEncoder() {
  const bool remove = !finished_;
  close();
  if (remove) std::remove(partial_.c_str());
}

void VideoEncoder::close() {
  if (fmt_ && fmt_->pb) avio_closep(&fmt_->pb);
  if (fmt_) avformat_free_context(fmt_);
  fmt_ = nullptr;
  avcodec_free_context(&enc_);
  av_frame_free(&frame_);
  av_packet_free(&pkt_);
  sws_freeContext(sws_);
  sws_ = nullptr;
}

void VideoEncoder::drain(bool flushing) {
  for (;;) {
    const int r = avcodec_receive_packet(enc_, pkt_);
    if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return;
    check(r, "video encoding failed");
    av_packet_rescale_ts(pkt_, enc_->time_base, stream_->time_base);
    pkt_->stream_index = stream_->index;
    const int w = av_interleaved_write_frame(fmt_, pkt_);  // takes ownership of the packet data
    if (w < 0) throw std::runtime_error("cannot write video to " + opt_.path + ": " + av_error(w));
  }
}

void VideoEncoder::add_frame(const std::uint8_t* rgba) {
  if (finished_) throw std::logic_error("VideoEncoder::add_frame after finish");
  check(av_frame_make_writable(frame_), "av_frame_make_writable");
  const std::uint8_t* src[1] = {rgba};
  const int stride[1] = {opt_.width * 4};
  sws_scale(sws_, src, stride, 0, opt_.height, frame_->data, frame_->linesize);
  frame_->pts = frames_++;
  check(avcodec_send_frame(enc_, frame_), "video encoding failed");
  drain(false);
}

void VideoEncoder::finish() {
  if (finished_) return;
  check(avcodec_send_frame(enc_, nullptr), "video flush failed");
  drain(true);
  check(av_write_trailer(fmt_), "cannot finalise video " + opt_.path);
  if (avio_closep(&fmt_->pb) < 0) throw InputError(opt_.path, "cannot write output file");
  finished_ = true;
  close();
  if (std::rename(partial_.c_str(), opt_.path.c_str()) != 0)
    throw InputError(opt_.path, std::string("cannot write output file: ") + std::strerror(errno));
}

VideoProbe probe_video(const std::string& path) {
  VideoProbe p;
  AVFormatContext* fmt = nullptr;
  if (int e = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr); e < 0)
    throw std::runtime_error(path + ": cannot open video: " + av_error(e));
  struct Guard {
    AVFormatContext** f;
    AVCodecContext* c = nullptr;
    AVPacket* pkt = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    ~Guard() {
      avcodec_free_context(&c);
      av_packet_free(&pkt);
      av_frame_free(&frame);
      avformat_close_input(f);
    }
  } g{&fmt};
  if (int e = avformat_find_stream_info(fmt, nullptr); e < 0) throw std::runtime_error(path + ": no stream info: " + av_error(e));
  const AVCodec* dec = nullptr;
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &dec, 0);
  if (si < 0 || !dec) throw std::runtime_error(path + ": no video stream");
  g.c = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(g.c, fmt->streams[si]->codecpar);
  if (int e = avcodec_open2(g.c, dec, nullptr); e < 0) throw std::runtime_error(path + ": cannot open decoder: " + av_error(e));
  p.width = g.c->width;
  p.height = g.c->height;
  p.codec = dec->name;
  p.duration_s = fmt->duration > 0 ? fmt->duration / static_cast<double>(AV_TIME_BASE) : 0;
  auto receive = [&] {
    while (avcodec_receive_frame(g.c, g.frame) == 0) {
      ++p.frames;
      av_frame_unref(g.frame);
    }
  };
  while (av_read_frame(fmt, g.pkt) >= 0) {
    if (g.pkt->stream_index == si) {
      if (int e = avcodec_send_packet(g.c, g.pkt); e < 0 && e != AVERROR(EAGAIN))
        throw std::runtime_error(path + ": decoding failed: " + av_error(e));
      receive();
    }
    av_packet_unref(g.pkt);
  }
  avcodec_send_packet(g.c, nullptr);
  receive();
  return p;
}

}  // namespace animat::render
