"""Checks the server-manager XMLs of the plugin against the filter headers, so that a
parameter added to a filter cannot be forgotten in ParaView:

- every class of the module (Filters/vtk*.h with a vtkStandardNewMacro) has a proxy;
- every setter a header declares (vtkSet...Macro, or `void SetX(arg)`) is the command of
  a property of that class's proxy, except those listed in NOT_PROPERTIES with the reason,
  and every command of a property is such a setter (or one of vtkAlgorithm's or
  vtkAbstractPolyDataReader's);
- every property default equals the default of the member it sets: the core option
  struct's (Filters/Core/*.h, `double X = 0.1;`) for a member the filter's constructor
  copies from one (`this->X = defaults.Y;`), else the member initializer (`int X = Y;`);
  every member without an initializer is copied from a core default;
- every property and every proxy carries Documentation, and a property's tooltip (the text
  of its Documentation) is at most TOOLTIP_CHARACTERS long (more goes into long_help);
- every filter is in the menu of CurvatureCyclesMenu.xml, category "Curvature Cycles" with
  preserve_order, in pipeline order, and carries no ShowInMenu hint (ParaView 5.11 sorts the
  proxies of such a hint alphabetically into the category before the menu XML is read);
  every reader has a ReaderFactory hint;
- a proxy may name a ParaView-only subclass (Plugin/Display/vtkPV*.h) of a module class; it is
  checked as that class's proxy;
- every enumeration entry and every boolean default is a value the setter accepts;
- the all-in-one filter (Curvature Cycles (all steps)) has each stage option of
  ALL_IN_ONE_STAGE_OPTIONS, its default copied from the named core field, with the default and
  the domain of the stage filter's property of the same name;
- array names (Filters/Core/ArrayNames.h): no C++ file of the filters, the command line,
  the tests, the benchmarks or the plugin's Display classes spells one as a literal (they
  use ArrayNames::X); every array name the Python and ParaView scripts and the C++ examples
  read (GetArray("X"), CellData["X"], ("CELLS", "X")) is one the header defines or one of
  VTK's own, and so is every array the plugin's settings (Plugin/*.cxx, the JSON of
  "standard_presets") give a colour map.

    python3 Plugin/Testing/TestServerManagerXML.py <source dir>

Plain Python (no VTK, no ParaView), so it runs in either build.
"""

import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

# The tests' one checker (Testing/Python/checker.py), also under pvpython.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402

# Setters that are deliberately not properties, with the reason.
# Module classes without a proxy, with the reason.
WITHOUT_PROXY = {
    "vtkSurfaceOBJReader": "ParaView reads .obj itself; a second reader of the same extension "
                           "would make the GUI ask which reader on every open",
    "vtkSurfacePLYReader": "ParaView reads .ply itself (same reason)",
}

NOT_PROPERTIES = {
    # Convenience spellings of SetInputConnection(port, ...), which the input properties use.
    ("vtkCyclePairing", "SetSurfaceConnection"),
    ("vtkCyclePairing", "SetCyclesConnection"),
    ("vtkCyclePairing", "SetSecondCyclesConnection"),
    ("vtkHandleTunnelLoops", "SetSurfaceConnection"),
    ("vtkHandleTunnelLoops", "SetCyclesConnection"),
    ("vtkCutToDisk", "SetSurfaceConnection"),
    ("vtkCutToDisk", "SetCyclesConnection"),
}

# ParaView's tooltip is the whole Documentation text of a property: a few lines at most.
TOOLTIP_CHARACTERS = 250
# Filters > Curvature Cycles, in the order a pipeline uses them (the all-in-one first).
MENU_ORDER = ["CurvatureCycles", "CurvatureFrame", "CurvatureEdgeWeights", "FundamentalCycles",
              "CyclePairing", "HandleTunnelLoops", "RemoveSmallHandles", "CutToDisk"]

PROPERTY_TAGS = {"IntVectorProperty", "DoubleVectorProperty", "IdTypeVectorProperty",
                 "StringVectorProperty", "InputProperty", "ProxyProperty"}

SETTER_MACRO = re.compile(r"\bvtkSet\w*Macro\(\s*(\w+)")
SETTER_METHOD = re.compile(r"\bvoid\s+(Set\w+)\(\s*(?!\))[^)]")
# Data members with their default, as the style guide writes them: `double Tolerance = 0.1;`
MEMBER_DEFAULT = re.compile(r"^\s+(?:bool|int|double|vtkIdType)\s+(\w+)\s*=\s*([^;]+);", re.M)
ENUM_VALUE = re.compile(r"\b([A-Z][A-Z0-9_]+)\s*=\s*(-?\d+)")
# Commands of vtkAlgorithm that every filter has, and of vtkAbstractPolyDataReader that the
# readers have; not declared in the module's headers.
INHERITED_COMMANDS = {"SetInputConnection", "SetInputArrayToProcess", "SetFileName"}


def header_defaults(header):
    """{member: default as a number} from the member initializers of a header."""
    with open(header) as f:
        text = f.read()
    enums = {name: int(value) for name, value in ENUM_VALUE.findall(text)}
    defaults = {}
    for name, value in MEMBER_DEFAULT.findall(text):
        value = value.strip()
        if value in ("true", "false"):
            defaults[name] = 1.0 if value == "true" else 0.0
        elif value in enums:
            defaults[name] = float(enums[value])
        else:
            try:
                defaults[name] = float(value)
            except ValueError:
                pass  # an expression: not compared
    return defaults


CORE_ENUM = re.compile(r"enum class (\w+)(?:\s*:\s*[\w:]+)?\s*\{(.*?)\}", re.S)
CORE_STRUCT = re.compile(r"^struct (\w+)\s*\{(.*?)^\};", re.S | re.M)
CORE_FIELD = re.compile(r"^\s*(?:[\w:<>]+\s+)+(\w+)\s*=\s*([^;]+);", re.M)
# In a filter's constructor: `const FundamentalCycleOptions cycles;` then
# `this->TreeType = static_cast<int>(cycles.Tree);` or `this->Tighten = cycles.Tighten;`.
CTOR_STRUCT = re.compile(r"const\s+(\w+)\s+(\w+)\s*;")
CTOR_COPY = re.compile(r"this->(\w+)\s*=\s*(?:static_cast<[\w:]+>\(\s*)?(\w+)\.(\w+)\s*\)?\s*;")
# The defaults two filters share, set by one template of vtkCurvatureCyclesStages.h through
# the setters: `filter->SetTreeType(static_cast<int>(cycles.Tree));`, called by each
# constructor as `SetSharedCycleDefaults(this);`.
SHARED_DEFAULTS = re.compile(r"^void (Set\w+Defaults)\(\w+\* \w+\)\s*\{(.*?)^\}", re.S | re.M)
SHARED_CALL = re.compile(r"\b(Set\w+Defaults)\(this\);")
SETTER_COPY = re.compile(
    r"\w+->Set(\w+)\(\s*(?:static_cast<[\w:]+>\(\s*)?(\w+)\.(\w+)\s*\)?\s*\);")
# A member without a default of its own (`int TreeType;`, or zeroed: `int TreeType{};`).
MEMBER_WITHOUT_DEFAULT = re.compile(
    r"^\s+(?:bool|int|double|vtkIdType)\s+(\w+)\s*(?:\{\})?;", re.M)


def strip_comments(text):
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", "", text, flags=re.S))


def core_defaults(source):
    """{struct: {field: number}} from the option structs of Filters/Core (enums by value)."""
    texts = []
    for header in sorted(glob.glob(os.path.join(source, "Filters", "Core", "*.h"))):
        with open(header) as f:
            texts.append(strip_comments(f.read()))
    enums = {}
    for text in texts:
        for name, body in CORE_ENUM.findall(text):
            value = -1
            for entry in [e.strip() for e in body.split(",") if e.strip()]:
                entry_name, _, explicit = entry.partition("=")
                value = int(explicit) if explicit.strip() else value + 1
                enums["%s::%s" % (name, entry_name.strip())] = float(value)
    constants = {"NoId": -1.0, "true": 1.0, "false": 0.0}
    structs = {}
    for text in texts:
        for name, body in CORE_STRUCT.findall(text):
            fields = {}
            for field, value in CORE_FIELD.findall(body):
                value = value.strip()
                if value in constants:
                    fields[field] = constants[value]
                elif "::".join(value.split("::")[-2:]) in enums:
                    fields[field] = enums["::".join(value.split("::")[-2:])]
                else:
                    try:
                        fields[field] = float(value)
                    except ValueError:
                        pass  # an expression: not a default a property can take
            structs[name] = fields
    return structs


def constructor_defaults(name, cxx, structs):
    """{member: (core struct and field, value)} for the members the constructor copies."""
    with open(cxx) as f:
        text = strip_comments(f.read())
    match = re.search(r"\b%s::%s\(\)\s*\{(.*?)^\}" % (name, name), text, re.S | re.M)
    if match is None:
        return {}
    copied = {}
    bodies = [match.group(1)]
    called = set(SHARED_CALL.findall(match.group(1)))
    if called:
        with open(os.path.join(os.path.dirname(cxx), "vtkCurvatureCyclesStages.h")) as f:
            shared = dict(SHARED_DEFAULTS.findall(strip_comments(f.read())))
        bodies += [shared.get(helper, "") for helper in sorted(called)]
    for body in bodies:
        variables = {var: struct for struct, var in CTOR_STRUCT.findall(body)}
        for member, var, field in CTOR_COPY.findall(body) + SETTER_COPY.findall(body):
            struct = variables.get(var)
            if struct in structs and field in structs[struct]:
                copied[member] = ("%s::%s" % (struct, field), structs[struct][field])
    return copied


def header_setters(header):
    with open(header) as f:
        text = f.read()
    setters = {"Set" + name for name in SETTER_MACRO.findall(text)}
    setters |= set(SETTER_METHOD.findall(text))
    return setters


def module_classes(source):
    classes = []
    for header in sorted(glob.glob(os.path.join(source, "Filters", "vtk*.h"))):
        name = os.path.splitext(os.path.basename(header))[0]
        cxx = os.path.join(source, "Filters", name + ".cxx")
        if os.path.exists(cxx) and "vtkStandardNewMacro(%s)" % name in open(cxx).read():
            classes.append((name, header))
    return classes


def paraview_subclasses(source):
    """{vtkPVX: vtkX} for the ParaView-only subclasses of Plugin/Display."""
    found = {}
    for header in sorted(glob.glob(os.path.join(source, "Plugin", "Display", "vtkPV*.h"))):
        with open(header) as f:
            match = re.search(r"class\s+\w+\s+(vtkPV\w+)\s*:\s*public\s+(vtk\w+)", f.read())
        if match:
            found[match.group(1)] = match.group(2)
    return found


def proxies(source):
    """{module class: (xml file, group, proxy element)}; a proxy of a subclass of
    Plugin/Display counts for its module class."""
    subclasses = paraview_subclasses(source)
    found = {}
    for path in sorted(glob.glob(os.path.join(source, "Plugin", "*.xml"))):
        for group in ET.parse(path).getroot().iter("ProxyGroup"):
            for proxy in group:
                if proxy.get("class"):
                    name = subclasses.get(proxy.get("class"), proxy.get("class"))
                    found[name] = (os.path.basename(path), group.get("name"), proxy)
    return found


ARRAY_NAME = re.compile(r'constexpr const char\* (\w+) = "([^"]+)";')
# Where scripts name an array: GetArray("X"), GetAbstractArray("X"), CellData["X"],
# ColorBy(..., ("CELLS", "X")), DirectionField = ["POINTS", "X"].
SCRIPT_ARRAY_USES = [
    re.compile(r"""Get(?:Abstract)?Array\(\s*["']([^"']+)["']"""),
    re.compile(r"""(?:CellData|PointData|FieldData)\[\s*["']([^"']+)["']\s*\]"""),
    re.compile(r"""["'](?:POINTS|CELLS|FIELD)["']\s*,\s*["']([^"']+)["']"""),
]
# Arrays of VTK and ParaView that scripts may read besides the module's own.
VTK_ARRAY_NAMES = {"vtkGhostType", "GlobalIds", "ProcessId", "No scale array"}
# The C++ sources that must use the constants of ArrayNames.h instead of literals.
CXX_USING_NAMES = ["Filters/*.cxx", "Filters/CLI/*.cxx", "Testing/Cxx/*.cxx", "Testing/Cxx/*.h",
                   "Testing/Benchmarks/*.cxx", "Plugin/Display/*.cxx"]
# The plugin's settings (a JSON string in C++): the arrays its colour map presets are for.
SETTINGS = ["Plugin/*.cxx"]
PRESETS = re.compile(r'"standard_presets"\s*:\s*\{([^}]*)\}')
PRESET_ARRAY = re.compile(r'"([^"]+)"\s*:')
# The scripts (and C++ examples, which use the installed module without the header).
SCRIPTS = ["Testing/Python/*.py", "Plugin/Testing/*.py", "Examples/Python/*.py",
           "Examples/ParaView/*.py", "Examples/Cxx/*.cxx"]


def check_array_names(source, check):
    """ArrayNames.h is the one place an array name is written (see the module docstring)."""
    with open(os.path.join(source, "Filters", "Core", "ArrayNames.h")) as f:
        names = dict((value, constant) for constant, value in ARRAY_NAME.findall(f.read()))
    check(names, "no array names found in Filters/Core/ArrayNames.h")
    for pattern in CXX_USING_NAMES:
        for path in sorted(glob.glob(os.path.join(source, pattern))):
            with open(path) as f:
                for number, line in enumerate(f, 1):
                    for value in re.findall(r'"([^"\\]+)"', line):
                        check(value not in names, "%s:%d: the literal \"%s\", use ArrayNames::%s"
                              % (os.path.relpath(path, source), number, value,
                                 names.get(value)))
    uses = 0
    for pattern in SCRIPTS:
        for path in sorted(glob.glob(os.path.join(source, pattern))):
            if os.path.abspath(path) == os.path.abspath(__file__):
                continue  # this file's own examples
            with open(path) as f:
                text = f.read()
            for regex in SCRIPT_ARRAY_USES:
                for match in regex.finditer(text):
                    uses += 1
                    name = match.group(1)
                    number = text.count("\n", 0, match.start()) + 1
                    check(name in names or name in VTK_ARRAY_NAMES,
                          "%s:%d: reads the array \"%s\", which "
                          "Filters/Core/ArrayNames.h does not define"
                          % (os.path.relpath(path, source), number, name))
    for pattern in SETTINGS:
        for path in sorted(glob.glob(os.path.join(source, pattern))):
            with open(path) as f:
                text = f.read()
            for presets in PRESETS.finditer(text):
                for name in PRESET_ARRAY.findall(presets.group(1)):
                    uses += 1
                    check(name in names, "%s: the colour map preset of \"%s\", an array "
                          "Filters/Core/ArrayNames.h does not define"
                          % (os.path.relpath(path, source), name))
    return len(names), uses


# The stage options the all-in-one filter (vtkCurvatureCycles) exposes: property -> (the
# stage proxy that has the same property, or None, and the core option field its default is
# copied from). Each must be a property of the all-in-one proxy whose constructor copies it
# from that field, with the stage proxy's default and domain (so the GUI offers the same
# choices in both places).
ALL_IN_ONE_STAGE_OPTIONS = {
    "Estimator": ("CurvatureFrame", "CurvatureFrameOptions::Method"),
    "AreaWeighted": ("CurvatureFrame", "CurvatureFrameOptions::AreaWeighted"),
    "NeighborhoodRings": ("CurvatureFrame", "CurvatureFrameOptions::NeighborhoodRings"),
    "FieldSmoothing": ("CurvatureFrame", "CurvatureFrameOptions::FieldSmoothing"),
    "FieldAlignment": ("CurvatureFrame", "CrossFieldOptions::FieldAlignment"),
    "SmoothingIterations": ("CurvatureFrame", "CurvatureFrameOptions::SmoothingIterations"),
    "TurbulenceThreshold": ("CurvatureFrame", "CurvatureFrameOptions::TurbulenceThreshold"),
    "AngleWeight": (None, "CombinedBasisOptions::AngleWeight"),
    "MaxLengthRatio": (None, "CombinedBasisOptions::MaxLengthRatio"),
    "RootsPerCycle": (None, "CombinedBasisOptions::RootsPerCycle"),
}


def domain_of(prop):
    """The domains of a property as comparable tuples (tag, attributes, entries)."""
    found = []
    for child in prop:
        if child.tag.endswith("Domain"):
            entries = tuple((e.get("value"), e.get("text")) for e in child.findall("Entry"))
            found.append((child.tag, tuple(sorted(child.attrib.items())), entries))
    return sorted(found)


def check_all_in_one(source, xml, structs, check):
    """The all-in-one filter offers its stages' options as the stages do (see
    ALL_IN_ONE_STAGE_OPTIONS)."""
    if not check("vtkCurvatureCycles" in xml, "no proxy of vtkCurvatureCycles"):
        return 0
    proxy = xml["vtkCurvatureCycles"][2]
    stages = {p.get("name"): p for _, group, p in xml.values() if group == "filters"}
    copied = constructor_defaults(
        "vtkCurvatureCycles", os.path.join(source, "Filters", "vtkCurvatureCycles.cxx"), structs)
    for name, (stage, field) in sorted(ALL_IN_ONE_STAGE_OPTIONS.items()):
        mine = proxy.find("*[@name='%s']" % name)
        if not check(mine is not None and mine.get("command") == "Set" + name,
                     "Curvature Cycles (all steps) has no property %s (command Set%s)"
                     % (name, name)):
            continue
        check(copied.get(name, ("",))[0] == field,
              "vtkCurvatureCycles' constructor copies %s from %s, expected %s"
              % (name, copied.get(name, ("nothing",))[0], field))
        if stage is None:
            continue
        theirs = stages[stage].find("*[@name='%s']" % name) if stage in stages else None
        if not check(theirs is not None, "%s has no property %s" % (stage, name)):
            continue
        check(mine.get("default_values") == theirs.get("default_values"),
              "%s defaults to %s in Curvature Cycles (all steps), %s in %s"
              % (name, mine.get("default_values"), theirs.get("default_values"), stage))
        check(domain_of(mine) == domain_of(theirs),
              "%s: domain %s in Curvature Cycles (all steps), %s in %s"
              % (name, domain_of(mine), domain_of(theirs), stage))
    return len(ALL_IN_ONE_STAGE_OPTIONS)


def check_menu(source, xml, check):
    """The Filters menu of CurvatureCyclesMenu.xml against the filter proxies."""
    filters = {proxy.get("name"): proxy for _, group, proxy in xml.values() if group == "filters"}
    path = os.path.join(source, "Plugin", "CurvatureCyclesMenu.xml")
    root = ET.parse(path).getroot() if os.path.exists(path) else None
    category = None if root is None else root.find("Category[@name='Curvature Cycles']")
    if not check(root is not None and root.tag == "ParaViewFilters" and category is not None,
                 "Plugin/CurvatureCyclesMenu.xml has no ParaViewFilters category Curvature Cycles"):
        return
    check(category.get("preserve_order") == "1",
          "the Curvature Cycles menu is sorted alphabetically (no preserve_order)")
    listed = [p.get("name") for p in category.findall("Proxy") if p.get("group") == "filters"]
    check(listed == MENU_ORDER and set(listed) == set(filters),
          "the Curvature Cycles menu lists %s, expected %s (every filter proxy: %s)"
          % (listed, MENU_ORDER, sorted(filters)))
    for name, proxy in sorted(filters.items()):
        hints = proxy.find("Hints")
        check(hints is None or hints.find("ShowInMenu") is None,
              "%s has a ShowInMenu hint, which ParaView sorts alphabetically "
              "into the menu before CurvatureCyclesMenu.xml is read" % name)


def main(source):
    check = Checker("TestServerManagerXML")
    names, uses = check_array_names(source, check)
    xml = proxies(source)
    classes = module_classes(source)
    structs = core_defaults(source)
    checked = 0
    check(classes, "no filter classes found under %s/Filters" % source)
    for name, header in classes:
        if name not in xml:
            check(name in WITHOUT_PROXY, "%s has no proxy in Plugin/*.xml" % name)
            continue
        path, group, proxy = xml[name]
        where = "%s (%s)" % (path, proxy.get("name"))
        properties = [p for p in proxy if p.tag in PROPERTY_TAGS]
        commands = {p.get("command") for p in properties}
        setters = header_setters(header)
        for setter in sorted(setters):
            check(setter in commands or (name, setter) in NOT_PROPERTIES,
                  "%s: %s::%s has no property" % (where, name, setter))
        for command in sorted(c for c in commands if c):
            check(command in setters or command in INHERITED_COMMANDS,
                  "%s: command %s is not a setter of %s" % (where, command, name))
        defaults = {m: (os.path.basename(header), v) for m, v in header_defaults(header).items()}
        copied = constructor_defaults(name, header[:-2] + ".cxx", structs)
        defaults.update(copied)
        with open(header) as f:
            uninitialized = MEMBER_WITHOUT_DEFAULT.findall(strip_comments(f.read()))
        for member in uninitialized:
            check(member in copied, "%s: %s::%s has no initializer and its constructor copies "
                  "no core default into it" % (where, name, member))
        checked += len(copied)
        for p in properties:
            member = (p.get("command") or "")[3:]
            if member in defaults and p.get("default_values") is not None:
                origin, value = defaults[member]
                xml_default = float(p.get("default_values").split()[0])
                check(abs(xml_default - value) <= 1e-12 * max(1.0, abs(value)),
                      "%s: %s defaults to %s in the XML, %s in %s"
                      % (where, p.get("name"), p.get("default_values"), value, origin))
        check(proxy.find("Documentation") is not None, "%s: the proxy has no Documentation" % where)
        for p in properties:
            doc = p.find("Documentation")
            if check(doc is not None and (doc.text or "").strip(),
                     "%s: property %s has no Documentation" % (where, p.get("name"))):
                tooltip = len(" ".join(doc.text.split()))
                check(tooltip <= TOOLTIP_CHARACTERS,
                      "%s: the tooltip of %s has %d characters (at most %d; put the rest into "
                      "long_help)" % (where, p.get("name"), tooltip, TOOLTIP_CHARACTERS))
            check(p.find("BooleanDomain") is None or p.get("default_values") in ("0", "1"),
                  "%s: boolean %s defaults to %r" % (where, p.get("name"), p.get("default_values")))
            enum = p.find("EnumerationDomain")
            if enum is not None:
                values = [e.get("value") for e in enum.findall("Entry")]
                check(p.get("default_values") in values, "%s: %s defaults to %s, not an entry of %s"
                      % (where, p.get("name"), p.get("default_values"), values))
        hints = proxy.find("Hints")
        if group == "sources":
            check(hints is not None and hints.find("ReaderFactory") is not None,
                  "%s: a reader without a ReaderFactory hint" % where)
    check_menu(source, xml, check)
    stage_options = check_all_in_one(source, xml, structs, check)
    print("%d classes, %d proxies, %d core defaults, %d array names, %d array reads in scripts, "
          "%d stage options of the all-in-one filter checked"
          % (len(classes), len(xml), checked, names, uses, stage_options))
    return check.result()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))
