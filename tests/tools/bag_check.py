#!/usr/bin/python3
"""Reads a bag with python3-rosbag (ROS's own Python client, not armsight's reader) and prints
what the C++ tests check as JSON: every topic with its type and message count, the frame ids,
the /tf_static transforms, the first CameraInfo of each camera and the first JointState. With
--raw-image TOPIC OUT it also writes that topic's first image's samples to OUT as packed
little-endian uint16 (16UC1) or float32 (32FC1) rows.

Usage: /usr/bin/python3 bag_check.py BAG [--raw-image TOPIC OUT]
"""
import json
import struct
import sys

import rosbag


def main():
    args = sys.argv[1:]
    bag_path = args[0]
    raw = None
    if len(args) == 4 and args[1] == "--raw-image":
        raw = (args[2], args[3])
    out = {"topics": {}, "frame_ids": {}, "tf_static": [], "camera_info": {}, "joint_states": None, "image": None}
    with rosbag.Bag(bag_path) as bag:
        info = bag.get_type_and_topic_info()
        for topic, t in info.topics.items():
            out["topics"][topic] = {"type": t.msg_type, "count": t.message_count}
        for topic, msg, _ in bag.read_messages():
            kind = msg._type
            if hasattr(msg, "header") and topic not in out["frame_ids"]:
                out["frame_ids"][topic] = msg.header.frame_id
            if kind == "tf2_msgs/TFMessage":
                for ts in msg.transforms:
                    tr, r = ts.transform.translation, ts.transform.rotation
                    out["tf_static"].append({"parent": ts.header.frame_id, "child": ts.child_frame_id,
                                             "xyz": [tr.x, tr.y, tr.z], "xyzw": [r.x, r.y, r.z, r.w]})
            elif kind == "sensor_msgs/CameraInfo" and topic not in out["camera_info"]:
                out["camera_info"][topic] = {"width": msg.width, "height": msg.height, "K": list(msg.K),
                                             "D": list(msg.D), "model": msg.distortion_model,
                                             "stamp": msg.header.stamp.to_sec()}
            elif kind == "sensor_msgs/JointState" and topic == "/joint_states" and out["joint_states"] is None:
                out["joint_states"] = {"names": list(msg.name), "position": list(msg.position),
                                       "stamp": msg.header.stamp.to_sec()}
            elif raw and kind == "sensor_msgs/Image" and topic == raw[0] and out["image"] is None:
                size = 2 if msg.encoding == "16UC1" else 4
                rows = [bytes(msg.data[v * msg.step:v * msg.step + msg.width * size]) for v in range(msg.height)]
                data = b"".join(rows)
                if msg.is_bigendian:
                    fmt = "H" if size == 2 else "f"
                    n = msg.width * msg.height
                    data = struct.pack("<%d%s" % (n, fmt), *struct.unpack(">%d%s" % (n, fmt), data))
                with open(raw[1], "wb") as f:
                    f.write(data)
                out["image"] = {"encoding": msg.encoding, "width": msg.width, "height": msg.height,
                                "stamp": msg.header.stamp.to_sec()}
    json.dump(out, sys.stdout, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
