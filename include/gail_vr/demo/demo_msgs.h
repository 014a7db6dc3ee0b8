#pragma once
// The messages of demonstration bags and of the demonstration node.
#include <gail_vr/DemonstrationInfo.h>
#include <gail_vr/DemonstrationSet.h>
#include <gail_vr/Transition.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
