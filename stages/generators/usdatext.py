"""Small helpers for writing USD ASCII (`#usda 1.0`) text from Python, standard library only.

The generators in this folder describe a stage as nested `Prim` objects and call `write_layer`.
Values are Python numbers, tuples (vectors), lists (arrays) or the wrappers below (tokens,
asset paths, paths); `TimeSamples` holds `{time: value}`.
"""

import math
import os


class Token(str):
    """A token value: written in double quotes like a string."""


class Asset(str):
    """An asset path: written as @path@."""


class Path(str):
    """A prim or property path: written as <path>."""


class TimeSamples(dict):
    """Time code -> value; written as `.timeSamples = { t: v, ... }`."""


def srgb(r, g, b):
    """Linear color3f (what USD stores) for a color picked on screen (sRGB-encoded), so a
    palette chosen by eye shows as chosen in the renderer's sRGB PNGs."""
    def decode(c):
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
    return (decode(r), decode(g), decode(b))


def fmt_number(v, digits=5):
    """Shortest readable text for a number: integers stay integers, floats keep `digits`
    decimals with trailing zeros dropped (and no negative zero)."""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    if math.isnan(v) or math.isinf(v):
        raise ValueError("USD text cannot hold %r here" % v)
    text = ("%." + str(digits) + "f") % v
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    if text in ("-0", ""):
        text = "0"
    return text


def fmt_value(v, digits=5):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, Asset):
        return "@%s@" % v
    if isinstance(v, Path):
        return "<%s>" % v
    if isinstance(v, str):
        return '"%s"' % v.replace("\\", "\\\\").replace('"', '\\"')
    if isinstance(v, tuple):
        return "(" + ", ".join(fmt_value(x, digits) for x in v) + ")"
    if isinstance(v, list):
        return fmt_array(v, digits)
    return fmt_number(v, digits)


def fmt_array(items, digits=5, per_line=None, indent=""):
    """`[a, b, c]`; long arrays are wrapped `per_line` elements a line for readable diffs."""
    parts = [fmt_value(x, digits) for x in items]
    if per_line is None or len(parts) <= per_line:
        return "[" + ", ".join(parts) + "]"
    lines = []
    for i in range(0, len(parts), per_line):
        lines.append(indent + "    " + ", ".join(parts[i:i + per_line]))
    return "[\n" + ",\n".join(lines) + "\n" + indent + "]"


class Attr:
    """One attribute: `[uniform] type name = value` and/or time samples, with metadata."""

    def __init__(self, type_name, name, value=None, samples=None, uniform=False, meta=None,
                 connect=None, digits=5, per_line=None, custom=False):
        self.type_name = type_name
        self.name = name
        self.value = value
        self.samples = samples
        self.uniform = uniform
        self.meta = meta or {}
        self.connect = connect
        self.digits = digits
        self.per_line = per_line
        self.custom = custom

    def lines(self, indent):
        head = indent + ("custom " if self.custom else "") + ("uniform " if self.uniform else "")
        head += "%s %s" % (self.type_name, self.name)
        out = []
        meta = ""
        if len(self.meta) == 1:
            (k, v), = self.meta.items()
            meta = " (%s = %s)" % (k, fmt_value(v))
        elif self.meta:
            inner = "".join("%s    %s = %s\n" % (indent, k, fmt_value(v))
                            for k, v in self.meta.items())
            meta = " (\n%s%s)" % (inner, indent)
        # Metadata belongs to the declaration, so an attribute with only time samples gets a
        # bare declaration line `type name (meta)` first.
        if self.value is not None or self.meta or (self.samples is None and self.connect is None):
            if self.value is None:
                out.append(head + meta)
            elif isinstance(self.value, list):
                out.append(head + " = " + fmt_array(self.value, self.digits, self.per_line,
                                                    indent) + meta)
            else:
                out.append(head + " = " + fmt_value(self.value, self.digits) + meta)
            meta = ""
        if self.samples is not None:
            out.append(head + ".timeSamples = {")
            for t in sorted(self.samples):
                v = self.samples[t]
                if isinstance(v, list):
                    text = fmt_array(v, self.digits, self.per_line, indent + "    ")
                else:
                    text = fmt_value(v, self.digits)
                out.append(indent + "    %s: %s," % (fmt_number(float(t), 4), text))
            out.append(indent + "}")
        if self.connect is not None:
            out.append(head + ".connect = <%s>" % self.connect)
        return out


class Rel:
    def __init__(self, name, targets, meta=None):
        self.name = name
        self.targets = targets if isinstance(targets, list) else [targets]
        self.meta = meta or {}

    def lines(self, indent):
        if len(self.targets) == 1:
            text = indent + "rel %s = <%s>" % (self.name, self.targets[0])
        else:
            text = indent + "rel %s = [%s]" % (self.name,
                                               ", ".join("<%s>" % t for t in self.targets))
        if not self.meta:
            return [text]
        out = [text + " ("]
        out.extend(indent + "    %s = %s" % (k, fmt_value(v)) for k, v in self.meta.items())
        out.append(indent + ")")
        return out


class Prim:
    """`def|over TYPE "name" (metadata) { properties; children }`."""

    def __init__(self, type_name, name, spec="def", meta=None):
        self.type_name = type_name
        self.name = name
        self.spec = spec
        self.meta = meta or []  # list of raw metadata lines, e.g. 'kind = "component"'
        self.props = []
        self.children = []
        self.comments = []

    def comment(self, text):
        self.comments.extend(text.splitlines())
        return self

    def attr(self, type_name, name, value=None, **kw):
        self.props.append(Attr(type_name, name, value, **kw))
        return self

    def rel(self, name, targets, meta=None):
        self.props.append(Rel(name, targets, meta))
        return self

    def child(self, prim):
        self.children.append(prim)
        return prim

    def blank(self):
        self.props.append(None)
        return self

    def lines(self, indent=""):
        out = [indent + "# " + c if c else indent + "#" for c in self.comments]
        head = indent + self.spec + (" " + self.type_name if self.type_name else "")
        head += ' "%s"' % self.name
        if self.meta:
            out.append(head + " (")
            out.extend(indent + "    " + m for m in self.meta)
            out.append(indent + ")")
        else:
            out.append(head)
        out.append(indent + "{")
        inner = indent + "    "
        for p in self.props:
            if p is None:
                out.append("")
            else:
                out.extend(p.lines(inner))
        for i, c in enumerate(self.children):
            if self.props or i > 0:
                out.append("")
            out.extend(c.lines(inner))
        out.append(indent + "}")
        return out


def layer_text(root_prims, doc, default_prim, start=None, end=None, comments=()):
    """The whole layer: header metadata, then the root prims."""
    out = ["#usda 1.0", "("]
    out.append('    doc = """%s"""' % doc)
    out.append('    defaultPrim = "%s"' % default_prim)
    out.append("    metersPerUnit = 1")
    out.append('    upAxis = "Y"')
    if start is not None:
        out.append("    startTimeCode = %s" % fmt_number(start))
        out.append("    endTimeCode = %s" % fmt_number(end))
        out.append("    timeCodesPerSecond = 24")
        out.append("    framesPerSecond = 24")
    out.append(")")
    out.append("")
    for c in comments:
        out.append("# " + c if c else "#")
    if comments:
        out.append("")
    for i, p in enumerate(root_prims):
        if i:
            out.append("")
        out.extend(p.lines())
    out.append("")
    return "\n".join(out)


def write_layer(name, text):
    """Writes stages/<name>.usda next to this generators folder; returns the path."""
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(os.path.dirname(here), name + ".usda")
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    size = os.path.getsize(path)
    print("wrote %s (%d bytes)" % (os.path.relpath(path), size))
    return path


# ---------------------------------------------------------------------------------------------
# Shared stage pieces


def render_settings(camera_path, resolution=(1280, 720), subdivision_level=2, extra=None):
    """`/Render/Settings`: the RenderSettings prim every stage carries."""
    render = Prim("Scope", "Render")
    settings = render.child(Prim("RenderSettings", "Settings"))
    settings.rel("camera", camera_path)
    settings.attr("uniform int2", "resolution", tuple(resolution))
    settings.attr("uniform float", "pixelAspectRatio", 1.0)
    settings.attr("int", "stylized:subdivisionLevel", subdivision_level)
    for type_name, name, value in extra or []:
        settings.attr(type_name, name, value)
    return render


def toon_material(name, diffuse_colors, diffuse_positions, specular_colors=None,
                  specular_positions=None, interpolation="constant", specular_model="blinn",
                  extra=None, doc=None, display_colors=True):
    """A Material with one `StylizedToon` surface shader named `Toon`. Ramp colors are given
    as picked on screen (sRGB) and written linear, unless `display_colors` is False."""
    if display_colors:
        diffuse_colors = [srgb(*c) for c in diffuse_colors]
        specular_colors = [srgb(*c) for c in specular_colors or []]
    mat = Prim("Material", name)
    if doc:
        mat.comment(doc)
    shader = Prim("Shader", "Toon")
    shader.attr("uniform token", "info:id", Token("StylizedToon"))
    shader.attr("color3f[]", "inputs:diffuseRamp:colors", [tuple(c) for c in diffuse_colors],
                digits=4)
    shader.attr("float[]", "inputs:diffuseRamp:positions", list(diffuse_positions), digits=4)
    shader.attr("token", "inputs:diffuseRamp:interpolation", Token(interpolation))
    shader.attr("token", "inputs:specularModel", Token(specular_model))
    if specular_colors:
        shader.attr("color3f[]", "inputs:specularRamp:colors",
                    [tuple(c) for c in specular_colors], digits=4)
        shader.attr("float[]", "inputs:specularRamp:positions", list(specular_positions),
                    digits=4)
        shader.attr("token", "inputs:specularRamp:interpolation", Token("constant"))
    for type_name, attr_name, value in extra or []:
        shader.attr(type_name, attr_name, value, digits=4)
    shader.attr("token", "outputs:surface")
    mat.child(shader)
    return mat


def connect_surface(material, material_path):
    """`outputs:surface.connect` from the Material to its `Toon`/`LitSphere` shader."""
    shader = material.children[0]
    material.props.insert(0, Attr("token", "outputs:surface",
                                  connect="%s/%s.outputs:surface" % (material_path, shader.name)))
    return material


def camera(name, position, target, focal_length=50.0, aperture=(36.0, 20.25),
           clipping=(0.1, 100.0)):
    """A perspective Camera at `position` aimed at `target` (translate, rotateY yaw,
    rotateX pitch; the camera looks down its local -Z with +Y up)."""
    dx, dy, dz = (target[i] - position[i] for i in range(3))
    yaw = math.degrees(math.atan2(-dx, -dz))
    pitch = math.degrees(math.atan2(dy, math.hypot(dx, dz)))
    cam = Prim("Camera", name)
    cam.attr("token", "projection", Token("perspective"))
    cam.attr("float", "focalLength", focal_length)
    cam.attr("float", "horizontalAperture", aperture[0])
    cam.attr("float", "verticalAperture", aperture[1])
    cam.attr("float2", "clippingRange", tuple(clipping))
    cam.attr("double3", "xformOp:translate", tuple(position))
    cam.attr("float", "xformOp:rotateY", yaw, digits=4)
    cam.attr("float", "xformOp:rotateX", pitch, digits=4)
    cam.attr("uniform token[]", "xformOpOrder",
             [Token("xformOp:translate"), Token("xformOp:rotateY"), Token("xformOp:rotateX")])
    return cam


def aim_angles(direction):
    """(rotateY yaw, rotateX pitch) in degrees that turn local -Z onto `direction` with the
    op order translate, rotateY, rotateX (used for lights, which emit along local -Z)."""
    dx, dy, dz = direction
    yaw = math.degrees(math.atan2(-dx, -dz))
    pitch = math.degrees(math.atan2(dy, math.hypot(dx, dz)))
    return yaw, pitch
