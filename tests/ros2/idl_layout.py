#!/usr/bin/env python3
"""Compares the wire types of idl/dds/ with the IDL that ROS 2's rosidl generates.

  idl_layout.py IDL_DDS_DIR SHARE_DIR [SHARE_DIR ...]

For every struct `Name_` in module `pkg::msg::dds_` of IDL_DDS_DIR/*.idl (the types the project
puts on the wire, DDS type name pkg::msg::dds_::Name_), it reads rosidl's SHARE_DIR/pkg/msg/Name.idl
(the IDL rosidl_adapter makes from Name.msg, from which rmw_cyclonedds_cpp serializes with the DDS
type name pkg::msg::dds_::Name_) and checks the two declare the same members in the same order,
with the same types, array sizes and bounds, and the same constants (module Name_Constants).
Prints one line per type; exits 1 on any difference, naming the type and the member.
"""
import pathlib
import re
import sys


def strip_annotations(text):
    """Removes comments, #include lines and @annotation(...) blocks (strings may hold parens)."""
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"^\s*#[^\n]*", "", text, flags=re.M)
    out, i = [], 0
    while i < len(text):
        if text[i] == "@":
            m = re.match(r"@\w+\s*", text[i:])
            i += m.end()
            if i < len(text) and text[i] == "(":
                depth, in_str = 0, False
                while i < len(text):
                    c = text[i]
                    if in_str:
                        if c == "\\":
                            i += 1
                        elif c == '"':
                            in_str = False
                    elif c == '"':
                        in_str = True
                    elif c == "(":
                        depth += 1
                    elif c == ")":
                        depth -= 1
                        if depth == 0:
                            i += 1
                            break
                    i += 1
            continue
        out.append(text[i])
        i += 1
    return "".join(out)


def normalize_type(t):
    """rdhnet_msgs::msg::dds_::ObservedEntity_ and rdhnet_msgs::msg::ObservedEntity -> one name."""
    t = re.sub(r"\s+", "", t)

    def name(m):
        parts = [p for p in m.group(0).split("::") if p != "dds_"]
        last = parts[-1]
        if len(parts) > 1 and last.endswith("_"):
            last = last[:-1]
        return "::".join(parts[:-1] + [last])

    return re.sub(r"[A-Za-z_][\w]*(::[A-Za-z_][\w]*)+", name, t)


PRIMITIVES = {"boolean", "octet", "char", "wchar", "float", "double", "int8", "uint8", "int16",
              "uint16", "int32", "uint32", "int64", "uint64", "string", "wstring", "sequence"}


def qualify(t, pkg):
    """A struct named without its module (Gid) -> pkg::msg::Gid, as rosidl always writes it."""
    return re.sub(r"(?<![\w:])([A-Za-z_]\w*)(?![\w:])",
                  lambda m: m.group(1) if m.group(1) in PRIMITIVES or not pkg
                  else f"{pkg}::msg::{m.group(1)}", t)


def structs(text, pkg=""):
    """{struct name: [(type, member, array size)]} of one IDL file, typedefs resolved and struct
    types qualified with `pkg`::msg where written without a module."""
    text = strip_annotations(text)
    typedefs = {}  # rosidl declares arrays as typedefs: typedef uint8 uint8__16[16];
    for m in re.finditer(r"typedef\s+(.+?)\s+(\w+)\s*(\[\s*\d+\s*\])\s*;", text):
        typedefs[m.group(2)] = (m.group(1), re.sub(r"\s", "", m.group(3)))
    found = {}
    for m in re.finditer(r"struct\s+(\w+)\s*\{(.*?)\};", text, flags=re.S):
        members = []
        for decl in m.group(2).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            dm = re.match(r"(.+?)\s+(\w+)\s*(\[\s*\d+\s*\])?$", decl)
            if not dm:
                raise ValueError(f"cannot read member declaration '{decl}'")
            t, size = dm.group(1).strip(), re.sub(r"\s", "", dm.group(3) or "")
            if t in typedefs and not size:
                t, size = typedefs[t]
            members.append((normalize_type(qualify(t, pkg)), dm.group(2), size))
        found[m.group(1)] = members
    return found


def constants(text):
    """{module name: [(type, name, value)]} of the <Name>_Constants modules of one IDL file."""
    text = strip_annotations(text)
    found = {}
    for m in re.finditer(r"module\s+(\w+_Constants)\s*\{(.*?)\};", text, flags=re.S):
        found[m.group(1)] = [(c.group(1), c.group(2), c.group(3).strip())
                             for c in re.finditer(r"const\s+(\w+)\s+(\w+)\s*=\s*([^;]+);",
                                                  m.group(2))]
    return found


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    ours_dir = pathlib.Path(argv[1])
    shares = [pathlib.Path(s) for s in argv[2:]]
    bad = 0
    checked = 0
    for path in sorted(ours_dir.glob("*.idl")):
        text = path.read_text()
        module = re.search(r"module\s+(\w+)\s*\{\s*module\s+msg\s*\{", text)
        if not module or not re.search(r"module\s+dds_\s*\{", text):
            print(f"{path.name}: no module <pkg>::msg::dds_", file=sys.stderr)
            bad += 1
            continue
        pkg = module.group(1)
        for struct, members in structs(text, pkg).items():
            name = struct[:-1] if struct.endswith("_") else struct
            candidates = [s / pkg / "msg" / f"{name}.idl" for s in shares]
            theirs_path = next((c for c in candidates if c.is_file()), None)
            if theirs_path is None:
                print(f"{pkg}/msg/{name}: rosidl's {name}.idl not found under "
                      + ", ".join(str(s) for s in shares))
                bad += 1
                continue
            theirs = structs(theirs_path.read_text()).get(name)
            if theirs is None:
                print(f"{pkg}/msg/{name}: {theirs_path} declares no struct {name}")
                bad += 1
                continue
            checked += 1
            # The message's constants, where it declares any, as rosidl declares them.
            ours_c = constants(text).get(f"{name}_Constants")
            theirs_c = constants(theirs_path.read_text()).get(f"{name}_Constants")
            if ours_c != theirs_c:
                bad += 1
                print(f"DIFFERENT: {pkg}::msg::{name}_Constants: ours {ours_c}, rosidl's {theirs_c}")
                continue
            if ours_c:
                print(f"same: {pkg}::msg::{name}_Constants ({len(ours_c)} constants)")
            if theirs == members:
                print(f"same: {pkg}::msg::dds_::{struct} ({len(members)} members) = "
                      f"{theirs_path.name} of {pkg}")
                continue
            bad += 1
            print(f"DIFFERENT: {pkg}::msg::dds_::{struct} ({path.name}) and {theirs_path}:")
            for i in range(max(len(members), len(theirs))):
                a = members[i] if i < len(members) else None
                b = theirs[i] if i < len(theirs) else None
                if a != b:
                    print(f"  member {i}: ours {a}, rosidl's {b}")
    print(f"{checked} types compared, {bad} different or missing")
    return 1 if bad or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
