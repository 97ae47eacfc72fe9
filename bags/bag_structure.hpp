#pragma once
/// @file A structural check of a ROS 1 bag (format 2.0) before librosbag_storage reads it.
/// rosbag trusts the lengths and offsets in the file: a corrupt index offset makes it read
/// outside its chunk buffer (found by fuzzing). This walks every record once and checks what
/// rosbag will follow: record and field lengths within the file, every chunk's records within
/// the chunk (decompressed: none, lz4, bz2), every index entry pointing at a message record of
/// its connection, the bag header's index position and counts, every chunk info's chunk position.
///
/// Format: http://wiki.ros.org/Bags/Format/2.0.

#include <string>

namespace armsight::bags {

/// Throws std::runtime_error "bag PATH: truncated, corrupt or not a ROS 1 bag (WHAT at byte N)".
/// A bag that was not closed (no index: index_pos 0) passes: rosbag itself reports it.
void CheckBagStructure(const std::string& path);

}  // namespace armsight::bags
