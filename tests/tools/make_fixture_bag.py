#!/usr/bin/python3
"""Writes a ROS 1 bag by hand with the rosbag Python API (not with armsight), as a real robot cell
would record one: the depth PNGs of a render folder as sensor_msgs/Image 16UC1 on
/<name>/depth/image_rect_raw with their CameraInfo, the cameras NOT triggered together (camera k's
stamps are k * 4 ms late), a colour image topic to be ignored, /tf_static chaining base_link ->
<name>_link -> <name>_depth_optical_frame, and /joint_states from the render's truth.csv at the
frames' times shifted by 2 ms with a gripper joint the robot lacks and the names in another order.

Usage: /usr/bin/python3 make_fixture_bag.py RENDER_DIR OUT.bag [MODE]
MODE (bad input for the tests): ok (default), nodepth (no depth topic), noinfo (no CameraInfo),
rgb (the depth as rgb8), badnames (joints named j1..j6), hidden (two depth topics of one camera).
"""
import math
import sys

import numpy as np
import rosbag
import rospy
from geometry_msgs.msg import TransformStamped
from PIL import Image as PilImage
from sensor_msgs.msg import CameraInfo, Image, JointState
from tf2_msgs.msg import TFMessage


def read_simple_yaml_cameras(path):
    """The camera names and poses of a render's cameras.yaml (the lines this script needs)."""
    cams = []
    for line in open(path):
        s = line.strip()
        if s.startswith("- name:"):
            cams.append({"name": s.split(":", 1)[1].strip()})
        elif s.startswith("intrinsics:"):
            body = s[s.index("{") + 1:s.index("distortion")]
            kv = dict(p.split(":") for p in body.replace(" ", "").strip(",").split(","))
            cams[-1]["K"] = {k: float(v) for k, v in kv.items()}
        elif s.startswith("T_world_camera:"):
            xyz = s[s.index("xyz: [") + 6:s.index("]")]
            q = s[s.index("quaternion_wxyz: [") + 18:s.rindex("]")]
            cams[-1]["xyz"] = [float(v) for v in xyz.split(",")]
            cams[-1]["wxyz"] = [float(v) for v in q.split(",")]
    return cams


def stamp(t):
    return rospy.Time.from_sec(max(t, 1e-9))


def main():
    render, out = sys.argv[1], sys.argv[2]
    mode = sys.argv[3] if len(sys.argv) > 3 else "ok"
    cams = read_simple_yaml_cameras(render + "/cameras.yaml")
    names = ["front", "side"]
    truth = {}
    header = None
    for line in open(render + "/truth.csv"):
        cells = line.strip().split(",")
        if header is None:
            header = cells
            continue
        truth.setdefault(int(cells[0]), (float(cells[2]), [math.radians(float(v)) for v in cells[3:]]))
    with rosbag.Bag(out, "w") as bag:
        tf = TFMessage()
        for k, cam in enumerate(cams):
            # base_link -> NAME_link (the camera body at the optical frame's origin, turned so that
            # the optical frame is a fixed rotation below it, as camera drivers publish it).
            body = TransformStamped()
            body.header.stamp = stamp(0)
            body.header.frame_id = "base_link"
            body.child_frame_id = names[k] + "_link"
            body.transform.translation.x, body.transform.translation.y, body.transform.translation.z = cam["xyz"]
            # q_world_optical = q_world_link * q_link_optical with q_link_optical = (-0.5, 0.5, -0.5, 0.5) (xyzw)
            w, x, y, z = cam["wxyz"]
            lo = (0.5, 0.5, -0.5, 0.5)  # wxyz of the inverse of q_link_optical
            qw = w * lo[0] - x * lo[1] - y * lo[2] - z * lo[3]
            qx = w * lo[1] + x * lo[0] + y * lo[3] - z * lo[2]
            qy = w * lo[2] - x * lo[3] + y * lo[0] + z * lo[1]
            qz = w * lo[3] + x * lo[2] - y * lo[1] + z * lo[0]
            body.transform.rotation.x, body.transform.rotation.y, body.transform.rotation.z, body.transform.rotation.w = qx, qy, qz, qw
            optical = TransformStamped()
            optical.header.stamp = stamp(0)
            optical.header.frame_id = names[k] + "_link"
            optical.child_frame_id = names[k] + "_depth_optical_frame"
            optical.transform.rotation.x, optical.transform.rotation.y = -0.5, 0.5
            optical.transform.rotation.z, optical.transform.rotation.w = -0.5, 0.5
            tf.transforms += [body, optical]
        bag.write("/tf_static", tf, stamp(0))
        for f in sorted(truth):
            t, q = truth[f]
            for k, cam in enumerate(cams):
                tk = t + 0.004 * k
                if mode != "nodepth":
                    png = np.array(PilImage.open("%s/%s/depth_%06d.png" % (render, cam["name"], f)), dtype=np.uint16)
                    im = Image()
                    im.header.stamp = stamp(tk)
                    im.header.frame_id = names[k] + "_depth_optical_frame"
                    im.height, im.width = png.shape
                    im.encoding = "rgb8" if mode == "rgb" else "16UC1"
                    im.is_bigendian = 0
                    if mode == "rgb":
                        im.step = im.width * 3
                        im.data = bytes(im.step * im.height)
                    else:
                        im.step = im.width * 2
                        im.data = png.astype("<u2").tobytes()
                    bag.write("/%s/depth/image_rect_raw" % names[k], im, im.header.stamp)
                    if mode == "hidden":
                        bag.write("/%s/depth/image_raw" % names[k], im, im.header.stamp)
                    if mode != "noinfo":
                        K = cam["K"]
                        ci = CameraInfo()
                        ci.header = im.header
                        ci.width, ci.height = im.width, im.height
                        ci.distortion_model = "plumb_bob"
                        ci.D = [0.0] * 5
                        ci.K = [K["fx"], 0, K["cx"], 0, K["fy"], K["cy"], 0, 0, 1]
                        ci.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]
                        ci.P = [K["fx"], 0, K["cx"], 0, 0, K["fy"], K["cy"], 0, 0, 0, 1, 0]
                        bag.write("/%s/depth/camera_info" % names[k], ci, ci.header.stamp)
                colour = Image()
                colour.header.stamp = stamp(tk)
                colour.header.frame_id = names[k] + "_color_optical_frame"
                colour.height, colour.width, colour.encoding, colour.step = 2, 2, "rgb8", 6
                colour.data = bytes(12)
                bag.write("/%s/color/image_raw" % names[k], colour, colour.header.stamp)
            # The encoders' clock: 2 ms after each frame, the joints there (linear between frames).
            nxt = truth.get(f + 1, None)
            prv = truth.get(f - 1, None)
            if nxt is not None:
                a = 0.002 / (nxt[0] - t)
                q_at = [(1 - a) * u + a * v for u, v in zip(q, nxt[1])]
            else:  # the last frame: extrapolated from the one before
                a = 0.002 / (t - prv[0])
                q_at = [(1 + a) * u - a * v for u, v in zip(q, prv[1])]
            if f == min(truth):  # one sample before the first frame, so that it is bracketed
                first = JointState()
                first.header.stamp = stamp(t)  # the first frame's own stamp: its truth as it is
                first.name = ["joint_%d" % (i + 1) for i in range(len(q))]
                first.position = q
                if mode == "badnames":
                    first.name = ["j%d" % (i + 1) for i in range(len(q))]
                first.name = ["gripper_finger"] + first.name[::-1]
                first.position = [0.01] + q[::-1]
                bag.write("/joint_states", first, first.header.stamp)
            q = q_at
            js = JointState()
            js.header.stamp = stamp(t + 0.002)
            joint = ["j%d" % (i + 1) for i in range(len(q))] if mode == "badnames" else \
                ["joint_%d" % (i + 1) for i in range(len(q))]
            js.name = ["gripper_finger"] + joint[::-1]
            js.position = [0.01] + q[::-1]
            bag.write("/joint_states", js, js.header.stamp)


if __name__ == "__main__":
    main()
