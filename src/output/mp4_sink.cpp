// The MP4 sink: RGBA frames -> yuv420p (BT.709) on the caller's thread, then a bounded queue,
// then libx264 -> MP4 muxer on the encoder thread; the file is written beside the target and
// renamed at the end. Converting before the queue keeps the encoder thread, which is x264's
// serial path (its lookahead runs there), doing nothing but encoding.
#include "output/mp4_sink.h"

extern "C" {
#include <libavformat/avformat.h>
}

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "image/atomic_file.h"
#include "output/bounded_queue.h"
#include "output/h264_encoder.h"
#include "output/yuv_convert.h"

namespace ambient::output {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

struct Mp4Sink::Impl {
  Mp4Options options;
  std::string path;
  image::TempFile temp;  // ".<name>.tmp-<pid>-<n>.mp4": the extension keeps tools happy
  detail::CodecContextPtr codec;
  detail::PacketPtr packet;
  AVFormatContext* format = nullptr;
  AVStream* stream = nullptr;
  BoundedQueue<detail::FramePtr> queue;   // converted frames, oldest first
  std::vector<detail::FramePtr> free_yuv;  // encoded frames' buffers for reuse; under `mutex`
  image::Image spare;                      // the last submitted image, for spare()
  std::thread thread;
  std::atomic<bool> cancelled{false};

  // shared with the encoder thread under `mutex`
  mutable std::mutex mutex;
  std::string error;  // first encoder-thread error, empty if none
  Mp4Stats stats;

  // producer side only
  long frames_queued = 0;
  int last_index = -1;
  bool closed = false;  // finish() or abort() ran, or a failure stopped the sink
  std::string failure;  // why the sink stopped, if it failed; finish() repeats it
  detail::FramePtr pending;  // the frame beginFrame() started, filled by writeRows()
  int pending_index = -1, pending_rows = 0;
  double pending_convert_ms = 0.0;  // conversion time of the frame not yet queued

  Impl(const std::string& p, const Mp4Options& o)
      : options(o),
        path(p),
        temp(p, ".mp4"),
        queue(static_cast<size_t>(o.queue_frames < 1 ? 1 : o.queue_frames)) {}

  ~Impl() { release(); }

  // encoder and muxer, both opened before the thread starts so errors surface here
  void open() {
    codec = detail::openH264Encoder(options, true);
    packet.reset(av_packet_alloc());
    if (!packet) throw EncodeError("out of memory allocating a packet");
    openMuxer();
  }

  void openMuxer() {
    // the muxer is named explicitly; the temporary name is never a guess for the format
    int ret = avformat_alloc_output_context2(&format, nullptr, "mp4", temp.path().c_str());
    if (ret < 0 || format == nullptr)
      throw EncodeError("cannot create the MP4 muxer: " + detail::avError(ret));
    stream = avformat_new_stream(format, nullptr);
    if (stream == nullptr) throw EncodeError("cannot add a video stream");
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;
    ret = avcodec_parameters_from_context(stream->codecpar, codec.get());
    if (ret < 0) throw EncodeError("cannot copy encoder parameters: " + detail::avError(ret));

    ret = avio_open(&format->pb, temp.path().c_str(), AVIO_FLAG_WRITE);
    if (ret < 0) throw EncodeError("cannot write '" + path + "': " + detail::avError(ret));

    // faststart: the trailer moves the index (moov) before the data, for streaming playback
    AVDictionary* dict = nullptr;
    av_dict_set(&dict, "movflags", "+faststart", 0);
    ret = avformat_write_header(format, &dict);
    av_dict_free(&dict);
    if (ret < 0)
      throw EncodeError("cannot write the MP4 header of '" + path + "': " + detail::avError(ret));
  }

  // the encoder thread: convert, encode, mux until the queue closes; then flush and trailer
  void run() {
    try {
      while (std::optional<detail::FramePtr> frame = queue.pop()) {
        if (cancelled) return;
        encode(frame->get());
        recycle(std::move(*frame));
      }
      if (cancelled) return;
      sendAndMux(nullptr);
      const auto t0 = Clock::now();
      const int ret = av_write_trailer(format);
      if (ret < 0) throw EncodeError("cannot finish '" + path + "': " + detail::avError(ret));
      std::lock_guard lock(mutex);
      stats.mux_ms += msSince(t0);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex);
      error = e.what();
      queue.cancel();  // unblocks a producer waiting in write()
    }
  }

  void encode(AVFrame* yuv) {
    yuv->pts = stats.frames;  // frame n at n/fps; only this thread writes stats.frames
    sendAndMux(yuv);
    std::lock_guard lock(mutex);
    ++stats.frames;
  }

  // producer side: a recycled (or, while the queue fills, new) yuv420p buffer to convert into
  detail::FramePtr takeYuv() {
    detail::FramePtr yuv;
    {
      std::lock_guard lock(mutex);
      if (!free_yuv.empty()) {
        yuv = std::move(free_yuv.back());
        free_yuv.pop_back();
      }
    }
    if (!yuv) yuv = detail::allocYuvFrame(options.width, options.height);
    // libavcodec may still hold a reference: then this gives the frame fresh buffers
    const int ret = av_frame_make_writable(yuv.get());
    if (ret < 0) throw EncodeError("cannot reuse the video frame: " + detail::avError(ret));
    return yuv;
  }

  // producer side: image rows [y0, y0 + rows) (y0 and rows even) into the same rows of `yuv`;
  // the time goes into the stats with the frame (push), one lock a frame rather than a band
  void convertRows(const uint8_t* rgba, int y0, int rows, AVFrame* yuv) {
    const auto t0 = Clock::now();
    const YuvPlanes planes{yuv->data[0],     yuv->data[1],     yuv->data[2],
                           yuv->linesize[0], yuv->linesize[1], yuv->linesize[2]};
    rgbaRowsToYuv420Bt709(rgba, options.width, y0, rows, planes);
    pending_convert_ms += msSince(t0);
  }

  // one frame (or nullptr to flush) into x264, every packet it returns into the muxer
  void sendAndMux(const AVFrame* frame) {
    auto t0 = Clock::now();
    double encode_ms = 0.0, mux_ms = 0.0;
    int ret = avcodec_send_frame(codec.get(), frame);
    if (ret < 0) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
    for (;;) {
      ret = avcodec_receive_packet(codec.get(), packet.get());
      encode_ms += msSince(t0);
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) break;
      if (ret < 0) throw EncodeError("H.264 encoding failed: " + detail::avError(ret));
      t0 = Clock::now();
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      ret = av_interleaved_write_frame(format, packet.get());
      mux_ms += msSince(t0);
      if (ret < 0) throw EncodeError("cannot write '" + path + "': " + detail::avError(ret));
      t0 = Clock::now();
    }
    std::lock_guard lock(mutex);
    stats.encode_ms += encode_ms;
    stats.mux_ms += mux_ms;
  }

  // an encoded frame's buffers, kept for the next conversion (never more than the queue holds
  // plus the one being converted)
  void recycle(detail::FramePtr&& yuv) {
    std::lock_guard lock(mutex);
    if (free_yuv.size() < queue.capacity() + 1) free_yuv.push_back(std::move(yuv));
  }

  // the checks of write(), submit() and beginFrame(): open, index increasing; EncodeError
  void checkNext(int index) const;
  // the checks, the conversion, then the frame into the queue
  void enqueue(const image::Image& frame, int index);
  // a converted frame into the queue (blocks while it is full)
  void push(detail::FramePtr&& yuv, int index);

  std::string takeError() {
    std::lock_guard lock(mutex);
    return error;
  }

  void join() {
    if (thread.joinable()) thread.join();
  }

  // frees FFmpeg state and closes the file (idempotent)
  void release() {
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
      format = nullptr;
    }
    codec.reset();
    packet.reset();
  }

  // stop after a failure: drop the file and remember why, then throw
  [[noreturn]] void fail(const std::string& why) {
    stop();
    failure = why;
    throw EncodeError(why);
  }

  // stop the thread, drop the file: abort, or the end of a failed write or finish
  void stop() {
    cancelled = true;
    queue.cancel();
    join();
    release();
    temp.discard();
    closed = true;
  }
};

Mp4Sink::Mp4Sink(const std::string& path, const Mp4Options& options)
    : impl_(std::make_unique<Impl>(path, options)) {
  impl_->open();  // on failure ~Impl releases everything and TempFile removes the file
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

Mp4Sink::~Mp4Sink() {
  if (!impl_->closed) impl_->stop();
}

void Mp4Sink::Impl::checkNext(int index) const {
  if (closed) throw EncodeError(failure.empty() ? "'" + path + "' is already finished" : failure);
  if (index <= last_index)
    throw EncodeError("frame index " + std::to_string(index) + " does not increase");
}

void Mp4Sink::Impl::enqueue(const image::Image& frame, int index) {
  checkNext(index);
  if (frame.width != options.width || frame.height != options.height) {
    throw EncodeError("frame " + std::to_string(index) + " is " + std::to_string(frame.width) +
                      "x" + std::to_string(frame.height) + ", the video is " +
                      std::to_string(options.width) + "x" + std::to_string(options.height));
  }
  detail::FramePtr yuv;
  try {
    yuv = takeYuv();
    convertRows(frame.rgba.data(), 0, frame.height, yuv.get());
  } catch (const EncodeError& e) {
    fail(e.what());
  }
  push(std::move(yuv), index);
}

void Mp4Sink::Impl::push(detail::FramePtr&& yuv, int index) {
  // a failed encoder thread cancels the queue, so push returns false instead of blocking
  const auto t0 = Clock::now();
  const bool queued = queue.push(std::move(yuv));
  {
    std::lock_guard lock(mutex);
    stats.write_wait_ms += msSince(t0);
    stats.convert_ms += pending_convert_ms;
  }
  pending_convert_ms = 0.0;
  const std::string why = takeError();
  if (!queued || !why.empty()) fail(why.empty() ? "'" + path + "' was aborted" : why);
  last_index = index;
  ++frames_queued;
}

void Mp4Sink::write(const image::Image& frame, int index) { impl_->enqueue(frame, index); }

void Mp4Sink::submit(image::Image&& frame, int index) {
  // converted before the call returns, so the same pixels can be drawn over for the next frame
  impl_->enqueue(frame, index);
  impl_->spare = std::move(frame);
}

image::Image Mp4Sink::spare() { return std::move(impl_->spare); }

void Mp4Sink::beginFrame(int index) {
  Impl& m = *impl_;
  m.checkNext(index);
  if (m.pending) throw EncodeError("beginFrame: frame " + std::to_string(m.pending_index) + " is not ended");
  try {
    m.pending = m.takeYuv();
  } catch (const EncodeError& e) {
    m.fail(e.what());
  }
  m.pending_index = index;
  m.pending_rows = 0;
}

void Mp4Sink::writeRows(const uint8_t* rgba, int y0, int rows) {
  Impl& m = *impl_;
  if (!m.pending) throw EncodeError("writeRows: no frame begun");
  // bands in order, each an even number of rows (a chroma row covers two)
  if (y0 != m.pending_rows || rows <= 0 || rows % 2 != 0 || y0 + rows > m.options.height)
    throw EncodeError("writeRows: " + std::to_string(rows) + " rows from row " + std::to_string(y0) +
                      " do not follow row " + std::to_string(m.pending_rows) + " of frame " +
                      std::to_string(m.pending_index) + " (bands go top to bottom, an even number of rows each)");
  m.convertRows(rgba, y0, rows, m.pending.get());
  m.pending_rows += rows;
}

void Mp4Sink::endFrame() {
  Impl& m = *impl_;
  if (!m.pending) throw EncodeError("endFrame: no frame begun");
  if (m.pending_rows != m.options.height)
    throw EncodeError("endFrame: frame " + std::to_string(m.pending_index) + " has " +
                      std::to_string(m.pending_rows) + " of " + std::to_string(m.options.height) + " rows");
  m.push(std::move(m.pending), m.pending_index);
}

void Mp4Sink::finish() {
  Impl& m = *impl_;
  if (m.closed) {
    if (!m.failure.empty()) throw EncodeError(m.failure);
    return;
  }
  if (m.frames_queued == 0) m.fail("no frames were rendered; '" + m.path + "' was not written");

  // drain: the thread encodes what is queued, flushes x264 and writes the trailer
  m.queue.close();
  m.join();
  const std::string error = m.takeError();
  if (!error.empty()) m.fail(error);

  // close the file, then make it visible under its real name
  const int ret = avio_closep(&m.format->pb);
  if (ret < 0) m.fail("cannot close '" + m.path + "': " + detail::avError(ret));
  m.release();
  try {
    m.temp.commit();
  } catch (const std::exception& e) {
    m.fail(e.what());
  }
  m.closed = true;
}

void Mp4Sink::abort() {
  if (!impl_->closed) impl_->stop();
}

Mp4Stats Mp4Sink::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

std::unique_ptr<Mp4Sink> makeMp4Sink(const std::string& path, const Mp4Options& options) {
  return std::make_unique<Mp4Sink>(path, options);
}

}  // namespace ambient::output
