#pragma once
// The lock-step messages and services of the simulator node.
#include <gail_vr/ActionBatch.h>
#include <gail_vr/GetTaskInfo.h>
#include <gail_vr/Reset.h>
#include <gail_vr/StepBatch.h>
