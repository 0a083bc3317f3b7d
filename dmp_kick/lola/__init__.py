"""The NAO V6's LoLA interface (no ROS): its msgpack messages and its Unix socket."""
