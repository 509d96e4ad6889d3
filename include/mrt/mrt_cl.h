/*
 * mrt OpenCL interop (since 1.1): an mrt context on the caller's own
 * cl_context, cl_device_id and cl_command_queue (as CLBlast and VkFFT take
 * them), and frames that already lie in a cl_mem of that context. A
 * separate header so that mrt.h stays free of OpenCL's: include this one
 * only where the program uses OpenCL itself (it includes <CL/cl.h> and
 * mrt.h).
 */
#ifndef MRT_MRT_CL_H
#define MRT_MRT_CL_H

#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 120
#endif
#include <CL/cl.h>

#include <mrt/mrt.h>

#ifdef __cplusplus
extern "C" {
#endif

/* An mrt context on the caller's OpenCL objects. `context` and `device`
 * (one of the context's devices) are retained, and released when the
 * context and its last tracker are gone (the refcounting of
 * mrt_context_destroy); the kernels are built for `device` in `context`,
 * through the program cache as mrt_context_create builds them. `queue` may
 * be NULL: each tracker then makes its own queue on the device. With a
 * queue (retained as well; an in-order queue of `context` on `device`;
 * CL_QUEUE_PROFILING_ENABLE gives the device stages of mrt_timings, which
 * are 0 without it) every tracker of the context enqueues all its commands
 * on it, which gives the caller this order:
 *  - a tracking call (mrt_track_frame, _tiles, _frame_cl, _warm_up) runs
 *    its commands after every command the caller enqueued before the call,
 *    and they are complete when it returns;
 *  - mrt_tracker_submit enqueues (and flushes) the frame's commands before
 *    it returns: commands the caller enqueues afterwards run after them, and
 *    mrt_tracker_collect waits only for that frame's own commands (and, the
 *    queue being in order, for what came before them).
 * Trackers that share a queue also share its order: their frames take
 * turns on the device.
 * MRT_INVALID_VALUE naming the argument for a NULL context or device, a
 * device not in the context, or a queue of another context or device or
 * out of order; a failed kernel build MRT_BUILD_PROGRAM_FAILURE. */
MRT_API mrt_status mrt_context_create_from_cl(cl_context context, cl_device_id device, cl_command_queue queue,
                                              mrt_context **out);

/* As mrt_track_frame, for a frame that lies in `buffer`, a cl_mem of the
 * tracker's context: height rows of params.stride bytes from byte `offset`.
 * offset + stride * (height - 1) + width must not pass the buffer's
 * CL_MEM_SIZE (MRT_INVALID_BUFFER_SIZE naming offset, stride and the
 * buffer's size); a NULL buffer or one of another context is
 * MRT_INVALID_VALUE naming buffer. The decoder reads the frame on the host,
 * so the call reads it back (one copy) and detects on that copy. On a
 * context with the caller's queue that read is enqueued on it, after the
 * caller's commands (the caller's kernel that writes the frame need not be
 * waited for); with the tracker's own queue, the caller's writes to the
 * buffer must be complete before the call. */
MRT_API mrt_status mrt_track_frame_cl(mrt_tracker *tracker, cl_mem buffer, size_t offset, mrt_pose *poses,
                                      size_t capacity, size_t *count, mrt_frame_info *info);

#ifdef __cplusplus
}
#endif

#endif /* MRT_MRT_CL_H */
