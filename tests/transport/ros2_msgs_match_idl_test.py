"""The ROS 2 package's .msg files (ros2/mdock_msgs/msg) declare exactly the fields, types
and order of the IDL mdock speaks on the wire (idl/mdock_msgs/msg): a ROS 2 node built from
the package then reads and writes the same bytes."""
import pathlib
import re
import sys

source = pathlib.Path(sys.argv[1])
msg_dir = source / "ros2" / "mdock_msgs" / "msg"
idl_dir = source / "idl" / "mdock_msgs" / "msg"

# ROS 2 field types and their IDL spelling (the rosidl mapping).
PRIMITIVES = {"bool": "boolean", "int8": "int8", "uint8": "uint8", "uint16": "uint16",
              "uint32": "uint32", "int32": "int32", "float32": "float", "float64": "double",
              "string": "string"}


def msg_fields(path):
    fields = []
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        kind, name = line.split()[:2]
        if "=" in name:
            continue  # a constant
        # A fixed array, uint8[8]: in IDL the size follows the name (uint8 name[8]).
        size = ""
        array = re.fullmatch(r"(\w+)\[(\d+)\]", kind)
        if array:
            kind, size = array.group(1), "[%s]" % array.group(2)
        if "/" in kind:
            pkg, typ = kind.split("/")
            kind = "%s::msg::dds_::%s_" % (pkg, typ)
        else:
            kind = PRIMITIVES[kind]
        fields.append((kind + size, name))
    return fields


def idl_fields(path):
    text = re.sub(r"//.*", "", path.read_text())
    body = re.search(r"struct\s+\w+_\s*\{(.*?)\};", text, re.S).group(1)
    return [(m.group(1) + (m.group(3) or ""), m.group(2))
            for m in re.finditer(r"([\w:]+)\s+(\w+)\s*(\[\d+\])?\s*;", body)]


problems = []
msgs = sorted(p.stem for p in msg_dir.glob("*.msg"))
idls = sorted(p.stem for p in idl_dir.glob("*.idl"))
if msgs != idls:
    problems.append("messages differ: ros2 %s, idl %s" % (msgs, idls))
for name in sorted(set(msgs) & set(idls)):
    a, b = msg_fields(msg_dir / (name + ".msg")), idl_fields(idl_dir / (name + ".idl"))
    if a != b:
        problems.append("%s: .msg %s != .idl %s" % (name, a, b))
    else:
        print("%s: %d fields match" % (name, len(a)))
cmake = (source / "ros2" / "mdock_msgs" / "CMakeLists.txt").read_text()
for name in msgs:
    if '"msg/%s.msg"' % name not in cmake:
        problems.append("ros2/mdock_msgs/CMakeLists.txt does not generate %s" % name)
if problems:
    print("FAIL: " + "; ".join(problems))
    sys.exit(1)
