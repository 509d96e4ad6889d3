#include "detect/detection_pipeline.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "detect/circle_offsets.hpp"

namespace mrt::detect {

DetectionPipeline::DetectionPipeline(const cl::Runtime &rt, const DetectionConfig &cfg)
    : rt_(rt), cfg_(cfg), queue_(rt.make_queue()) {
  const cl_context ctx = rt.context();
  const size_t full = size_t(cfg.width) * cfg.height;
  const size_t grid = size_t(cfg.grid_width()) * cfg.grid_height();
  mosaic_ = cl::make_buffer(ctx, CL_MEM_READ_ONLY, full);
  mask_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid);
  edges_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid);
  scores_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, grid * cfg.num_colors);
  counter_ = cl::make_buffer(ctx, CL_MEM_READ_WRITE, sizeof(cl_uint));
  list_ = cl::make_buffer(ctx, CL_MEM_WRITE_ONLY, sizeof(cl_uint2) * cfg.max_candidates);
  // Block maps (kernels/prelude.cl): which blocks of the mask, the edges and
  // the scores hold a set pixel, so Sobel and CSW skip the empty floor and
  // no kernel stores 0 again where its buffer holds 0 already. They start
  // as "maybe set": the buffers start undefined.
  const auto &tune = rt.tuning();
  if (tune.block_maps) {
    const size_t blocks =
        cl::pixel_items_x(tune, size_t(cfg.grid_width())) * cl::pixel_items_y(tune, size_t(cfg.grid_height()));
    std::vector<cl_uchar> unknown(blocks, 1);
    const cl_mem_flags init = CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR;
    mask_blocks_ = cl::make_buffer(ctx, init, blocks, unknown.data());
    edge_blocks_ = cl::make_buffer(ctx, init, blocks, unknown.data());
    score_blocks_ = cl::make_buffer(ctx, init, blocks, unknown.data());
  }

  std::vector<cl_short2> offsets = circle_offsets(cfg.circle_radius, cfg.votes);
  max_offset_ = max_offset(offsets);
  offsets_ = cl::make_buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(cl_short2) * offsets.size(),
                             offsets.data());

  const cl_program prog = rt.program();
  segment_ = cl::TypedKernel<cl::SegmentColorsArg>(prog);
  bind_segment();
  sobel_ = cl::TypedKernel<cl::SobelEdgesArg>(prog);
  bind_sobel();
  if (cfg.detector == MRT_DETECTOR_CHT) {
    cht_ = cl::TypedKernel<cl::ChtVotesArg>(prog);
    bind_cht();
  } else {
    csw_ = cl::TypedKernel<cl::CswVotesArg>(prog);
    bind_csw();
  }
  compact_ = cl::TypedKernel<cl::CompactCandidatesArg>(prog);
  bind_compact();
}

void DetectionPipeline::bind_segment() {
  using A = cl::SegmentColorsArg;
  const mrt_hsv_range &c0 = cfg_.colors[0];
  const mrt_hsv_range &c1 = cfg_.num_colors > 1 ? cfg_.colors[1] : cfg_.colors[0];
  set_segment_source(mosaic_, cl_int(cfg_.width));
  segment_.set(A::width, cl_int(cfg_.width));
  segment_.set(A::height, cl_int(cfg_.height));
  segment_.set(A::bayer, cl_int(cfg_.bayer));
  segment_.set(A::step, cl_int(cfg_.step));
  segment_.set(A::out_width, cl_int(cfg_.grid_width()));
  segment_.set(A::out_height, cl_int(cfg_.grid_height()));
  segment_.set(A::range0_lo, cl_uint(pack_hsv_low(c0)));
  segment_.set(A::range0_hi, cl_uint(pack_hsv_high(c0)));
  segment_.set(A::range1_lo, cl_uint(pack_hsv_low(c1)));
  segment_.set(A::range1_hi, cl_uint(pack_hsv_high(c1)));
  segment_.set(A::num_colors, cl_int(cfg_.num_colors));
  segment_.set(A::mask, mask_);
  segment_.set(A::flags, mask_blocks_);
  // Gains 1 (one region) until the tracker measures the frame's.
  decode::WhiteBalance none;
  none.grid = decode::make_region_grid(cfg_.width, cfg_.height, 1, 1);
  none.gains.resize(1);
  set_white_balance(none);
}

void DetectionPipeline::wait_for_gains_upload() {
  if (!wb_write_ev_) return;
  const cl_event last = wb_write_ev_.get();
  cl::cl_check(clWaitForEvents(1, &last), "wait for the last white balance upload");
  wb_write_ev_.reset();
}

void DetectionPipeline::set_white_balance(const decode::WhiteBalance &wb) {
  using A = cl::SegmentColorsArg;
  const std::vector<uint32_t> table = wb.packed();
  if (table.empty() || table.size() != size_t(wb.grid.count()))
    throw std::invalid_argument("white balance: " + std::to_string(table.size()) + " gains for " +
                                std::to_string(wb.grid.count()) + " regions");
  // Each work-item reads one region's gains: regions must not cut items.
  const auto &tune = rt_.tuning();
  const int item_w = int(tune.pixel_vec) * cfg_.step, item_h = int(tune.pixel_rows) * cfg_.step;
  if (wb.grid.region_width % item_w || wb.grid.region_height % item_h)
    throw std::invalid_argument("white balance regions of " + std::to_string(wb.grid.region_width) + " x " +
                                std::to_string(wb.grid.region_height) + " px cut the segment kernel's " +
                                std::to_string(item_w) + " x " + std::to_string(item_h) + " px items");
  if (table.size() != wb_regions_) {
    wait_for_gains_upload();  // it reads wb_table_, cleared below
    wb_gains_ = cl::make_buffer(rt_.context(), CL_MEM_READ_ONLY, sizeof(cl_uint) * table.size());
    wb_regions_ = table.size();
    segment_.set(A::wb_gains, wb_gains_);
    wb_table_.clear();  // the new buffer holds no table yet
  }
  segment_.set(A::wb_cols, cl_int(wb.grid.cols));
  segment_.set(A::wb_rows, cl_int(wb.grid.rows));
  segment_.set(A::wb_region_width, cl_int(wb.grid.region_width));
  segment_.set(A::wb_region_height, cl_int(wb.grid.region_height));
  // The gains of a steady scene are the last frame's: the device holds
  // them already (a command less a frame, and no wait on the last write;
  // four calibrated cameras made four of each).
  if (table == wb_table_) return;
  // Not blocking (a blocking write waits for every command before it on
  // the queue, a frame in flight included): the table stays in wb_table_
  // until the write is done, which the next upload waits for.
  wait_for_gains_upload();
  wb_table_ = table;
  cl::cl_check(clEnqueueWriteBuffer(queue_.get(), wb_gains_.get(), CL_FALSE, 0, sizeof(cl_uint) * wb_table_.size(),
                                    wb_table_.data(), 0, nullptr, wb_write_ev_.out()),
               "upload white balance gains");
}

DetectionPipeline::~DetectionPipeline() {
  if (queue_) clFinish(queue_.get());  // nothing to report from a destructor
}

void DetectionPipeline::bind_sobel() {
  using A = cl::SobelEdgesArg;
  sobel_.set(A::mask, mask_);
  sobel_.set(A::width, cl_int(cfg_.grid_width()));
  sobel_.set(A::height, cl_int(cfg_.grid_height()));
  sobel_.set(A::threshold, cl_int(cfg_.sobel_threshold));
  sobel_.set(A::exact, cl_int(cfg_.sobel_exact ? 1 : 0));
  sobel_.set(A::edges, edges_);
  sobel_.set(A::mask_flags, mask_blocks_);
  sobel_.set(A::edge_flags, edge_blocks_);
}

void DetectionPipeline::bind_cht() {
  using A = cl::ChtVotesArg;
  cht_.set(A::edges, edges_);
  cht_.set(A::width, cl_int(cfg_.grid_width()));
  cht_.set(A::height, cl_int(cfg_.grid_height()));
  cht_.set(A::offsets, offsets_);
  cht_.set(A::n_points, cl_int(cfg_.votes));
  cht_.set(A::max_offset, cl_int(max_offset_));
  cht_.set(A::num_colors, cl_int(cfg_.num_colors));
  cht_.set(A::scores, scores_);
}

void DetectionPipeline::bind_csw() {
  // CSW compacts its own scores (kernels/csw.cl): no compaction pass.
  using A = cl::CswVotesArg;
  csw_.set(A::edges, edges_);
  csw_.set(A::width, cl_int(cfg_.grid_width()));
  csw_.set(A::height, cl_int(cfg_.grid_height()));
  csw_.set(A::offsets, offsets_);
  csw_.set(A::n_points, cl_int(cfg_.votes));
  csw_.set(A::num_colors, cl_int(cfg_.num_colors));
  csw_.set(A::scores, scores_);
  csw_.set(A::edge_flags, edge_blocks_);
  csw_.set(A::score_flags, score_blocks_);
  csw_.set(A::reach, cl_int(max_offset_));
  csw_.set(A::threshold, cl_int(cfg_.vote_threshold));
  csw_.set(A::capacity, cl_uint(cfg_.max_candidates));
  csw_.set(A::counter, counter_);
  csw_.set(A::list, list_);
}

void DetectionPipeline::bind_compact() {
  using A = cl::CompactCandidatesArg;
  compact_.set(A::scores, scores_);
  compact_.set(A::width, cl_int(cfg_.grid_width()));
  compact_.set(A::height, cl_int(cfg_.grid_height()));
  compact_.set(A::num_colors, cl_int(cfg_.num_colors));
  compact_.set(A::threshold, cl_int(cfg_.vote_threshold));
  compact_.set(A::capacity, cl_uint(cfg_.max_candidates));
  compact_.set(A::counter, counter_);
  compact_.set(A::list, list_);
}

void DetectionPipeline::set_segment_source(const cl::Buffer &mosaic, cl_int stride) {
  segment_.set(cl::SegmentColorsArg::mosaic, mosaic);
  segment_.set(cl::SegmentColorsArg::stride, stride);
}

void DetectionPipeline::upload_frame(const uint8_t *frame, size_t stride, size_t size) {
  if (rt_.unified_memory()) {
    // The device reads host memory anyway (PoCL, integrated GPUs): let the
    // segment kernel read the caller's frame where it lies, stride and all,
    // instead of copying 4 MiB per frame.
    upload_events_ = 0;
    host_frame_ = cl::make_buffer(rt_.context(), CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR, size,
                                  const_cast<uint8_t *>(frame));
    set_segment_source(host_frame_, cl_int(stride));
    return;
  }
  use_device_mosaic();
  upload_events_ = 1;
  const size_t origin[3] = {0, 0, 0};
  const size_t region[3] = {size_t(cfg_.width), size_t(cfg_.height), 1};
  cl::cl_check(clEnqueueWriteBufferRect(queue_.get(), mosaic_.get(), CL_FALSE, origin, origin, region,
                                        size_t(cfg_.width), 0, stride, 0, frame, 0, nullptr,
                                        upload_ev_[0].out()),
               "upload frame");
}

void DetectionPipeline::use_device_mosaic() {
  if (!host_frame_) return;
  host_frame_.reset();
  set_segment_source(mosaic_, cl_int(cfg_.width));
}

void DetectionPipeline::upload_tiles(const uint8_t *const tiles[4], size_t tile_stride) {
  use_device_mosaic();
  upload_events_ = 4;
  enqueue_tile_upload(queue_.get(), mosaic_.get(), cfg_.width, cfg_.height, tiles, tile_stride, upload_ev_);
}

void DetectionPipeline::enqueue_2d(cl_kernel k, size_t w, size_t h, cl::Event &ev) {
  const auto &t = rt_.tuning();
  const size_t local[2] = {t.pixel_local_x, t.pixel_local_y};
  // Each work-item covers pixel_vec x pixel_rows pixels (kernels/prelude.cl).
  const size_t global[2] = {cl::round_up(cl::pixel_items_x(t, w), local[0]),
                            cl::round_up(cl::pixel_items_y(t, h), local[1])};
  cl::cl_check(clEnqueueNDRangeKernel(queue_.get(), k, 2, nullptr, global, local, 0, nullptr, ev.out()),
               "enqueue kernel");
}

void DetectionPipeline::run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) {
  enqueue_run();
  finish_run(out, total, times);
}

void DetectionPipeline::enqueue_run() {
  if (pending_.active) throw std::logic_error("DetectionPipeline::enqueue_run: the last run was not finished");
  const auto &t = rt_.tuning();
  const size_t gw = size_t(cfg_.grid_width()), gh = size_t(cfg_.grid_height());
  PendingRun &p = pending_;
  enqueue_2d(segment_.get(), gw, gh, p.segment);
  enqueue_2d(sobel_.get(), gw, gh, p.sobel);
  static const cl_uint zero = 0;
  cl::cl_check(clEnqueueWriteBuffer(queue_.get(), counter_.get(), CL_FALSE, 0, sizeof(zero), &zero, 0, nullptr,
                                    p.zero.out()),
               "reset candidate counter");
  if (cfg_.detector == MRT_DETECTOR_CHT) {
    const size_t tiles = ((gw + t.cht_tile_x - 1) / t.cht_tile_x) * ((gh + t.cht_tile_y - 1) / t.cht_tile_y);
    const size_t cht_global = tiles * t.cht_local, cht_local = t.cht_local;
    cl::cl_check(clEnqueueNDRangeKernel(queue_.get(), cht_.get(), 1, nullptr, &cht_global, &cht_local, 0,
                                        nullptr, p.vote.out()),
                 "enqueue cht_votes");
    // Each work-item of compaction scans compact_item_pixels pixels of its
    // group's chunk (cl::compact_groups).
    const size_t groups = cl::compact_groups(t, gw * gh * size_t(cfg_.num_colors));
    const size_t global = groups * t.compact_local, local = t.compact_local;
    cl::cl_check(clEnqueueNDRangeKernel(queue_.get(), compact_.get(), 1, nullptr, &global, &local, 0, nullptr,
                                        p.compact.out()),
                 "enqueue compact_candidates");
  } else {
    enqueue_2d(csw_.get(), gw, gh, p.vote);  // compacts as it goes
  }
  p.found = 0;
  cl::cl_check(clEnqueueReadBuffer(queue_.get(), counter_.get(), CL_FALSE, 0, sizeof(p.found), &p.found, 0, nullptr,
                                   p.count.out()),
               "read candidate count");
  const uint32_t guess = list_guess_ ? list_guess_ : readback_.first_guess;
  p.list_read = std::min<uint32_t>(guess, cfg_.max_candidates);
  staging_.resize(p.list_read);
  p.list.reset();
  if (p.list_read)
    cl::cl_check(clEnqueueReadBuffer(queue_.get(), list_.get(), CL_FALSE, 0, sizeof(cl_uint2) * p.list_read,
                                     staging_.data(), 0, nullptr, p.list.out()),
                 "read candidates");
  // Started now, not at the first wait.
  cl::cl_check(clFlush(queue_.get()), "clFlush");
  p.active = true;
}

void DetectionPipeline::finish_run(std::vector<RawCandidate> &out, uint32_t &total, DeviceTimes &times) {
  if (!pending_.active) throw std::logic_error("DetectionPipeline::finish_run: no run was enqueued");
  PendingRun &p = pending_;
  p.active = false;
  cl_event waits[2] = {p.count.get(), p.list.get()};
  cl::cl_check(clWaitForEvents(p.list ? 2 : 1, waits), "wait for the candidates");
  const uint32_t found = p.found;
  const uint32_t n = std::min<uint32_t>(found, cfg_.max_candidates);
  cl::Event rest;
  if (n > p.list_read) {
    // The guess fell short: the rest of the list, now that its length is known.
    staging_.resize(n);
    cl::cl_check(clEnqueueReadBuffer(queue_.get(), list_.get(), CL_TRUE, sizeof(cl_uint2) * p.list_read,
                                     sizeof(cl_uint2) * (n - p.list_read), staging_.data() + p.list_read, 0,
                                     nullptr, rest.out()),
                 "read candidates");
  }
  const uint64_t next = uint64_t(n) * readback_.margin_factor + readback_.margin_entries;
  list_guess_ = uint32_t(std::min<uint64_t>(next, cfg_.max_candidates));
  out.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    const cl_uint2 e = staging_[i];
    out[i] = RawCandidate{uint16_t(e.s[0] & 0xFFFF), uint16_t(e.s[0] >> 16), uint8_t(e.s[1] & 0xFF),
                          uint8_t((e.s[1] >> 8) & 0xFF)};
  }
  total = found;
  times.upload_ms = 0;
  for (int i = 0; i < upload_events_; ++i) times.upload_ms += cl::event_ms(upload_ev_[i]);
  times.segment_ms = cl::event_ms(p.segment);
  times.sobel_ms = cl::event_ms(p.sobel);
  times.detect_ms = cl::event_ms(p.vote);
  times.compact_ms = cl::event_ms(p.compact) + cl::event_ms(p.zero);
  times.readback_ms = cl::event_ms(p.count) + cl::event_ms(p.list) + cl::event_ms(rest);
}

}  // namespace mrt::detect
