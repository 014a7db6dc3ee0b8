#pragma once
// The messages of demonstration bags, under names that do not collide with the core.
//
// gencpp turns gail_vr/DemonstrationSet.msg into the typedef gail_vr::DemonstrationSet, which is
// also the name of the core's dataset struct (gail_vr/core/demonstrations.h): a translation unit
// that sees both does not compile. Included through this header, the message typedef is called
// gail_vr::DemonstrationSetMsg. It is the same type (gail_vr::DemonstrationSet_<std::allocator<void>>,
// wire name "gail_vr/DemonstrationSet", same md5), so it interoperates with code that includes the
// generated header directly. Include this header before anything else that pulls in
// gail_vr/DemonstrationSet.h (gail_vr/GetDemonstrations.h does).
#ifndef GAIL_VR_DEMONSTRATIONSET_MSG_RENAMED
#ifdef GAIL_VR_MESSAGE_DEMONSTRATIONSET_H
#error "gail_vr/DemonstrationSet.h was included before gail_vr/demo/demo_msgs.h: include it through demo_msgs.h"
#endif
#define GAIL_VR_DEMONSTRATIONSET_MSG_RENAMED
#define DemonstrationSet DemonstrationSetMsg
#include <gail_vr/DemonstrationSet.h>
#undef DemonstrationSet
#endif

#include <gail_vr/DemonstrationInfo.h>
#include <gail_vr/Transition.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
