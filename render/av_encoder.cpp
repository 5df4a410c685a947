// BGR frames -> swscale (yuv420p) -> libx264 (or FFmpeg's mpeg4) -> MP4 muxer; and a written
// MP4's frame count and first frame, read back.
#include "render/av_encoder.h"
#include "render/media_module.h"

#include <cmath>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace battswarm {
namespace {

std::string av_text(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

// The encoder behind AvEncoder (render/av_encoder.h documents the calls).
struct AvDevice final : EncoderDevice {
  std::string name;
  int w = 0, h = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  SwsContext* sws = nullptr;
  int64_t pts = 0;
  bool header = false, closed = false;

  [[noreturn]] void fail(const std::string& what, int err) const {
    throw std::runtime_error(name + ": " + what + (err < 0 ? " (" + av_text(err) + ")" : ""));
  }
  // sends one frame (nullptr flushes) and writes every packet the encoder gives back
  void encode(AVFrame* f) {
    int err = avcodec_send_frame(enc, f);
    if (err < 0) fail("cannot encode a frame", err);
    for (;;) {
      err = avcodec_receive_packet(enc, pkt);
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
      if (err < 0) fail("cannot encode a frame", err);
      av_packet_rescale_ts(pkt, enc->time_base, stream->time_base);
      pkt->stream_index = stream->index;
      err = av_interleaved_write_frame(fmt, pkt);
      av_packet_unref(pkt);
      if (err < 0) fail("cannot write the video (disk full?)", err);
    }
  }
  void write(const cv::Mat& bgr) override;
  void close() override;
  ~AvDevice() override {
    if (sws) sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&pkt);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }
};

// Opens the device's file; a throw leaves `m` to free what was opened.
void open(AvDevice& m, const std::filesystem::path& file, const std::filesystem::path& named, int width, int height,
          double fps, const AvEncoderOptions& opt) {
  m.name = named.string();
  const std::string path = file.string();
  m.w = width;
  m.h = height;
  const AVCodec* codec = opt.mpeg4 ? avcodec_find_encoder(AV_CODEC_ID_MPEG4) : avcodec_find_encoder_by_name("libx264");
  if (!codec) m.fail(opt.mpeg4 ? "MPEG-4 is not available in this FFmpeg" : "libx264 is not available in this FFmpeg", 0);
  int err = avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", path.c_str());
  if (err < 0 || !m.fmt) m.fail("cannot set up an MP4 file", err);
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.pkt = av_packet_alloc();
  if (!m.stream || !m.enc || !m.frame || !m.pkt) m.fail("out of memory", 0);
  // a whole-number rate as such (30/1), else in milliframes
  const AVRational rate = std::abs(fps - std::round(fps)) < 1e-9 ? AVRational{int(std::lround(fps)), 1}
                                                                  : AVRational{int(std::lround(fps * 1000)), 1000};
  m.enc->width = width;
  m.enc->height = height;
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  m.enc->time_base = av_inv_q(rate);
  m.enc->framerate = rate;
  m.enc->gop_size = std::max(1, int(std::lround(fps * 2)));  // a key frame every 2 s: seeking in a talk
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (opt.mpeg4) {
    // a fixed quantiser (2 best - 31): 4 keeps the states' colours and the text sharp
    m.enc->flags |= AV_CODEC_FLAG_QSCALE;
    m.enc->global_quality = FF_QP2LAMBDA * 4;
  } else {
    av_opt_set(m.enc->priv_data, "preset", opt.preset.c_str(), 0);
    av_opt_set_double(m.enc->priv_data, "crf", opt.crf, 0);
  }
  err = avcodec_open2(m.enc, codec, nullptr);
  if (err < 0) m.fail(opt.mpeg4 ? "cannot open the MPEG-4 encoder" : "cannot open the H.264 encoder (libx264)", err);
  err = avcodec_parameters_from_context(m.stream->codecpar, m.enc);
  if (err < 0) m.fail("cannot set up the video stream", err);
  m.stream->time_base = m.enc->time_base;
  m.stream->avg_frame_rate = rate;
  err = avio_open(&m.fmt->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (err < 0) m.fail("cannot write the video", err);
  err = avformat_write_header(m.fmt, nullptr);
  if (err < 0) m.fail("cannot write the video", err);
  m.header = true;
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  err = av_frame_get_buffer(m.frame, 0);
  if (err < 0) m.fail("out of memory", err);
  m.sws = sws_getContext(width, height, AV_PIX_FMT_BGR24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                         nullptr, nullptr);
  if (!m.sws) m.fail("cannot set up the colour conversion", 0);
}

}  // namespace

EncoderDevice* av_make_encoder(const std::filesystem::path& file, const std::filesystem::path& named, int width,
                               int height, double fps, const AvEncoderOptions& opt) {
  auto dev = std::make_unique<AvDevice>();
  open(*dev, file, named, width, height, fps, opt);
  return dev.release();
}

void AvDevice::write(const cv::Mat& bgr) {
  if (bgr.cols != w || bgr.rows != h || bgr.type() != CV_8UC3)
    fail("a frame of another size (" + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + ")", 0);
  int err = av_frame_make_writable(frame);
  if (err < 0) fail("out of memory", err);
  const uint8_t* src[1] = {bgr.data};
  const int stride[1] = {int(bgr.step[0])};
  sws_scale(sws, src, stride, 0, h, frame->data, frame->linesize);
  frame->pts = pts++;
  encode(frame);
}

void AvDevice::close() {
  if (closed) return;
  closed = true;
  encode(nullptr);
  const int err = av_write_trailer(fmt);
  if (err < 0) fail("cannot write the video's index (disk full?)", err);
  if (fmt->pb) {
    const int e = fmt->pb->error;
    if (avio_closep(&fmt->pb) < 0 || e < 0) fail("cannot write the video (disk full?)", e);
  }
}

VideoProbe av_probe_video(const std::filesystem::path& file) {
  VideoProbe out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, file.c_str(), nullptr, nullptr) < 0) return out;
  AVCodecContext* dec = nullptr;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const int index = avformat_find_stream_info(fmt, nullptr) >= 0
                        ? av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0)
                        : AVERROR_STREAM_NOT_FOUND;
  if (index >= 0 && pkt && frame) {
    const AVStream* st = fmt->streams[index];
    out.frames = int(st->nb_frames);  // MP4: the sample table's count, read from the index
    const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
    dec = codec ? avcodec_alloc_context3(codec) : nullptr;
    if (dec && avcodec_parameters_to_context(dec, st->codecpar) >= 0 && avcodec_open2(dec, codec, nullptr) >= 0) {
      // packets in until the first frame comes out (or the file ends: then the decoder is drained)
      bool got = false, eof = false;
      while (!got) {
        if (!eof) {
          const int r = av_read_frame(fmt, pkt);
          if (r < 0) {
            eof = true;
            avcodec_send_packet(dec, nullptr);
          } else {
            const bool ours = pkt->stream_index == index;
            const int sent = ours ? avcodec_send_packet(dec, pkt) : 0;
            av_packet_unref(pkt);
            if (sent < 0 && sent != AVERROR(EAGAIN)) break;
          }
        }
        const int r = avcodec_receive_frame(dec, frame);
        if (r == 0) {
          got = true;
          out.width = frame->width;
          out.height = frame->height;
        } else if (r != AVERROR(EAGAIN) || eof) {
          break;
        }
      }
    }
  }
  avcodec_free_context(&dec);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avformat_close_input(&fmt);
  return out;
}

}  // namespace battswarm
