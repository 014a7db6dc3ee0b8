#pragma once
// The package's generated messages and services, under names that do not collide with the core.
//
// gencpp puts gail_vr/StepBatch.msg into namespace gail_vr as the typedef gail_vr::StepBatchMsg,
// which is also the name of the core's struct (gail_vr/core/vec_env.h): a translation unit that
// sees both does not compile. Included through this header, the message typedef is called
// gail_vr::StepBatchMsg instead. It is the same type (gail_vr::StepBatch_<std::allocator<void>>,
// same wire name "gail_vr/StepBatch" and md5), so it interoperates with code that includes the
// generated header directly (and does not include the core). Include this header before anything
// else that pulls in a generated gail_vr header (Reset.h includes StepBatch.h).
#ifdef GAIL_VR_MESSAGE_STEPBATCH_H
#error "gail_vr/StepBatch.h was included before gail_vr/ros/msgs.h: include the messages through gail_vr/ros/msgs.h"
#endif
#define StepBatch StepBatchMsg
#include <gail_vr/StepBatch.h>
#include <gail_vr/Reset.h>
#undef StepBatch

#include <gail_vr/ActionBatch.h>
#include <gail_vr/GetTaskInfo.h>
