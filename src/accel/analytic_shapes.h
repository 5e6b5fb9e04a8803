// Private to src/accel: analytic spheres and disks as Embree user geometry (committed, unattached).
#pragma once

#include "lancer/accel/embree_accel.h"

#include <embree3/rtcore.h>

namespace lancer {

/// The shape's address must stay valid for the geometry's lifetime (the callbacks read it).
RTCGeometry new_sphere_geometry(RTCDevice device, const AccelSphere* sphere);
RTCGeometry new_disk_geometry(RTCDevice device, const AccelDisk* disk);

}  // namespace lancer
