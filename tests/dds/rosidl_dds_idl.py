#!/usr/bin/env python3
"""The DDS IDL that ROS 2's rosidl makes from .msg files, without a ROS 2 installation.

ROS 2 turns a package's msg/<Name>.msg into DDS types in two steps: rosidl_adapter
(rosidl_adapter/parser.py, rosidl_adapter/msg/__init__.py) parses the .msg and writes an
.idl, and rosidl_generator_dds_idl (rosidl_generator_dds_idl/__init__.py and
resource/msg.idl.em) turns that into the DDS IDL the RMWs compile, where a type is
`pkg::msg::dds_::Name_` and every field and constant name gets a trailing underscore. This
script does both steps at once for the subset of .msg that airground uses and writes one
IDL file per package (rosidl writes one per message: msg/<Name>_.idl):

    module pkg { module msg { module dds_ {
    module Name_Constants { const octet X_ = 0; };
    struct Name_ { double x_; sequence<float> ranges_; double covariance_[36]; };
    }; }; };

  --compare MSG_ROOT... --idl-dir DIR   compares DIR/<pkg>.idl with what rosidl makes from
                                        every package under the MSG_ROOTs, struct by
                                        struct; prints each difference as one line on
                                        stderr and exits 1, or prints one OK line.
  --generate MSG_ROOT... --out DIR      writes DIR/<pkg>.idl for every package.

A MSG_ROOT is a folder of packages, each with its messages in <pkg>/msg/*.msg. Bad input
(a malformed line, an unknown type, IDL this script does not read) is one line on stderr
naming file:line, exit code 2.
"""

import argparse
import math
import os
import re
import sys
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

# ---------------------------------------------------------------------------------------
# The rules, as rosidl has them.

# A .msg primitive type → its DDS IDL type: rosidl_adapter's MSG_TYPE_TO_IDL (.msg → IDL
# 4.2, e.g. uint32 → uint32; `char` is uint8 since Dashing, as in ROS 1) followed by
# rosidl_generator_dds_idl's EXPLICIT_TYPE_TO_IMPLICIT_TYPE (uint32 → unsigned long).
PRIMITIVE_TO_DDS = {
    'bool': 'boolean',
    'byte': 'octet',
    'char': 'octet',
    'int8': 'octet',
    'uint8': 'octet',
    'int16': 'short',
    'uint16': 'unsigned short',
    'int32': 'long',
    'uint32': 'unsigned long',
    'int64': 'long long',
    'uint64': 'unsigned long long',
    'float32': 'float',
    'float64': 'double',
    'string': 'string',
    'wstring': 'wstring',
}
INTEGER_BITS = {'byte': 8, 'char': 8, 'int8': 8, 'uint8': 8, 'int16': 16, 'uint16': 16,
                'int32': 32, 'uint32': 32, 'int64': 64, 'uint64': 64}
SIGNED_INTEGERS = {'int8', 'int16', 'int32', 'int64'}

# rosidl_generator_dds_idl appends `_` to the struct's, every member's and every
# constant's name (msg.idl.em: `@(member.name)_`, `const ... @(constant.name)_ = ...`), so
# that no ROS name collides with an IDL keyword.
NAME_SUFFIX = '_'
CONSTANT_NAME_SUFFIX = '_'
CONSTANT_MODULE_SUFFIX = '_Constants'  # rosidl_parser.definition.CONSTANT_MODULE_SUFFIX

# rosidl_adapter/parser.py's name patterns.
PACKAGE_NAME = re.compile(r'^(?!.*__)(?!.*_$)[a-z][a-z0-9_]*$')
FIELD_NAME = PACKAGE_NAME
MESSAGE_NAME = re.compile(r'^[A-Z][A-Za-z0-9]*$')
CONSTANT_NAME = re.compile(r'^[A-Z]([A-Z0-9_]?[A-Z0-9]+)*$')

# rosidl_adapter's struct.idl.em gives a message without fields this one member, since an
# IDL struct needs at least one.
EMPTY_MESSAGE_MEMBER = ('uint8', 'structure_needs_at_least_one_member')


class InputError(Exception):
    """Bad input: one line, naming the file and the line."""

    def __init__(self, path: str, line: Optional[int], message: str):
        super().__init__(f'{path}:{line}: {message}' if line else f'{path}: {message}')


# ---------------------------------------------------------------------------------------
# Messages and their DDS IDL.

@dataclass
class FieldType:
    """A field's type: a primitive or another message, maybe an array or a sequence."""
    primitive: Optional[str] = None        # 'float64', 'string', ...; None for a message
    package: Optional[str] = None          # a message's package
    message: Optional[str] = None          # a message's name
    string_bound: Optional[int] = None     # string<=N
    array_size: Optional[int] = None       # T[N]
    is_sequence: bool = False              # T[] or T[<=N]
    sequence_bound: Optional[int] = None   # T[<=N]

    def element_idl(self) -> str:
        """rosidl_generator_dds_idl's idl_typename of the element type."""
        if self.primitive is None:
            return f'{self.package}::msg::dds_::{self.message}{NAME_SUFFIX}'
        name = PRIMITIVE_TO_DDS[self.primitive]
        return f'{name}<{self.string_bound}>' if self.string_bound else name


@dataclass
class Member:
    """One struct member in DDS IDL terms (either side of a comparison)."""
    type: str                              # canonical: 'double', 'sequence<float, 5>', ...
    name: str
    dims: List[int] = field(default_factory=list)

    def __str__(self) -> str:
        return self.type + ' ' + self.name + ''.join(f'[{d}]' for d in self.dims)


@dataclass
class Constant:
    type: str                              # DDS IDL type
    name: str
    value: object                          # bool, int, float or str, as the IDL means it

    def __str__(self) -> str:
        return f'const {self.type} {self.name} = {literal(self.value)}'


@dataclass
class Message:
    package: str
    name: str
    path: str
    fields: List[Tuple[FieldType, str, int]] = field(default_factory=list)  # type, name, line
    constants: List[Tuple[str, str, object, int]] = field(default_factory=list)  # type, name, value, line

    def dependencies(self) -> List[Tuple[str, str]]:
        return [(t.package, t.message) for t, _, _ in self.fields if t.primitive is None]

    def members(self) -> List[Member]:
        """The struct's members, as rosidl_generator_dds_idl's msg.idl.em writes them."""
        result = []
        for ftype, name, _ in self.fields:
            element = ftype.element_idl()
            if ftype.array_size is not None:
                result.append(Member(element, name + NAME_SUFFIX, [ftype.array_size]))
            elif ftype.is_sequence:
                bound = f', {ftype.sequence_bound}' if ftype.sequence_bound else ''
                result.append(Member(f'sequence<{element}{bound}>', name + NAME_SUFFIX))
            else:
                result.append(Member(element, name + NAME_SUFFIX))
        return result

    def idl_constants(self) -> List[Constant]:
        result = []
        for ctype, name, value, _ in self.constants:
            # idl_literal: an int8 constant is an octet, so a negative value wraps (+256).
            if ctype == 'int8' and value < 0:
                value += 256
            result.append(Constant(PRIMITIVE_TO_DDS[ctype], name + CONSTANT_NAME_SUFFIX, value))
        return result


def literal(value) -> str:
    """An IDL literal (rosidl_generator_dds_idl's idl_literal)."""
    if isinstance(value, bool):
        return 'TRUE' if value else 'FALSE'
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        return '"' + value.replace('\\', '\\\\').replace('"', '\\"') + '"'
    return str(value)


# ---------------------------------------------------------------------------------------
# Reading .msg files (rosidl_adapter/parser.py: parse_message_string).

def parse_primitive_value(primitive: str, text: str, path: str, line: int):
    """A constant's or default's value (rosidl_adapter's parse_primitive_value_string)."""
    def bad(why: str):
        return InputError(path, line, f"value '{text}' is not a valid {primitive}: {why}")

    if primitive == 'bool':
        if text.lower() not in ('true', '1', 'false', '0'):
            raise bad("must be 'true' / '1' or 'false' / '0'")
        return text.lower() in ('true', '1')
    if primitive in INTEGER_BITS:
        bits = INTEGER_BITS[primitive]
        lower = -(2 ** (bits - 1)) if primitive in SIGNED_INTEGERS else 0
        upper = 2 ** (bits - 1) - 1 if primitive in SIGNED_INTEGERS else 2 ** bits - 1
        try:
            value = int(text, 0)  # decimal, or 0x / 0o / 0b since rosidl 2.1
        except ValueError:
            raise bad('not an integer') from None
        if not lower <= value <= upper:
            raise bad(f'outside {lower}..{upper}')
        return value
    if primitive in ('float32', 'float64'):
        try:
            return float(text)
        except ValueError:
            raise bad("must be a floating point number using '.' as the separator") from None
    if primitive in ('string', 'wstring'):
        for quote in ('"', "'"):
            if len(text) >= 2 and text[0] == quote and text[-1] == quote:
                inner = text[1:-1]
                if re.search(r'(?<!\\)' + quote, inner):
                    raise bad('inner quotes are not escaped')
                return inner.replace('\\' + quote, quote)
        return text
    raise bad('unknown primitive type')


def parse_type(text: str, package: str, path: str, line: int) -> FieldType:
    """`float64`, `string<=10`, `Point`, `geometry_msgs/Point`, `T[]`, `T[<=N]`, `T[N]`."""
    ftype = FieldType()
    base = text
    if text.endswith(']'):
        start = text.rfind('[')
        if start < 0:
            raise InputError(path, line, f"type '{text}' ends with ']' but has no '['")
        size = text[start + 1:-1]
        base = text[:start]
        if size == '':
            ftype.is_sequence = True
        else:
            bounded = size.startswith('<=')
            digits = size[2:] if bounded else size
            if not digits.isdigit() or int(digits) <= 0:
                raise InputError(path, line, f"array size in '{text}' must be an integer > 0, "
                                             "optionally after '<='")
            if bounded:
                ftype.is_sequence, ftype.sequence_bound = True, int(digits)
            else:
                ftype.array_size = int(digits)

    string_bound = re.match(r'^(w?string)<=(.*)$', base)
    if string_bound:
        if not string_bound.group(2).isdigit() or int(string_bound.group(2)) <= 0:
            raise InputError(path, line, f"string bound in '{text}' must be an integer > 0")
        ftype.primitive, ftype.string_bound = string_bound.group(1), int(string_bound.group(2))
    elif base in PRIMITIVE_TO_DDS:
        ftype.primitive = base
    elif base in ('time', 'duration'):
        raise InputError(path, line, f"'{base}' is ROS 1's; ROS 2 has builtin_interfaces/"
                                     f"{base.capitalize()}")
    else:
        parts = base.split('/')
        if len(parts) == 2:
            ftype.package, ftype.message = parts
        elif len(parts) == 1:
            # A bare name is a message of the same package. genmsg's (ROS 1's) rule that a
            # bare `Header` is std_msgs/Header is applied after all packages are read
            # (resolve_types), when it is known whether this package has a Header.
            ftype.package, ftype.message = package, base
        else:
            raise InputError(path, line, f"'{base}' is not a type")
        if not PACKAGE_NAME.match(ftype.package) or not MESSAGE_NAME.match(ftype.message):
            raise InputError(path, line, f"'{base}' is not a type (package/Message)")
    return ftype


def parse_msg(path: str, package: str) -> Message:
    name = os.path.splitext(os.path.basename(path))[0]
    if not MESSAGE_NAME.match(name):
        raise InputError(path, 1, f"'{name}' is not a valid message name ({MESSAGE_NAME.pattern})")
    msg = Message(package, name, path)
    try:
        with open(path, encoding='utf-8') as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(path, 1, f'cannot read: {e}') from None
    for number, raw in enumerate(lines, start=1):
        # Tabs are spaces; a comment runs from the first '#' to the end of the line, even
        # inside a string constant (as in rosidl_adapter's parse_message_string).
        line = raw.replace('\t', ' ')
        if '#' in line:
            line = line[:line.index('#')]
        line = line.strip()
        if not line:
            continue
        if line.startswith('@'):
            raise InputError(path, number, f"annotation '{line.split()[0]}' is not supported")
        type_text, _, rest = line.partition(' ')
        rest = rest.lstrip()
        if not rest:
            raise InputError(path, number, f"'{line}' is not a field (type name [default]) "
                                           "or a constant (type NAME=value)")
        if '=' in rest:
            # A constant: `type NAME=value` (spaces around '=' allowed).
            cname, _, value_text = rest.partition('=')
            cname, value_text = cname.rstrip(), value_text.strip()
            if type_text not in PRIMITIVE_TO_DDS:
                raise InputError(path, number, f"constant type '{type_text}' must be a primitive "
                                               "type, not an array or a message")
            if not CONSTANT_NAME.match(cname):
                raise InputError(path, number, f"'{cname}' is not a valid constant name "
                                               f"({CONSTANT_NAME.pattern})")
            if any(cname == c[1] for c in msg.constants):
                raise InputError(path, number, f"constant '{cname}' is defined twice")
            value = parse_primitive_value(type_text, value_text, path, number)
            msg.constants.append((type_text, cname, value, number))
        else:
            # A field: `type name` or `type name default` (ROS 2's default values).
            fname, _, default = rest.partition(' ')
            default = default.strip()
            ftype = parse_type(type_text, package, path, number)
            if not FIELD_NAME.match(fname):
                raise InputError(path, number, f"'{fname}' is not a valid field name "
                                               f"({FIELD_NAME.pattern})")
            if any(fname == f[1] for f in msg.fields):
                raise InputError(path, number, f"field '{fname}' is defined twice")
            if default:
                check_default(ftype, default, path, number)
            msg.fields.append((ftype, fname, number))
    if not msg.fields:
        msg.fields.append((FieldType(primitive=EMPTY_MESSAGE_MEMBER[0]), EMPTY_MESSAGE_MEMBER[1], 1))
    return msg


def check_default(ftype: FieldType, text: str, path: str, line: int) -> None:
    """A default value must parse (rosidl_adapter's parse_value_string); DDS IDL has none."""
    if ftype.primitive is None:
        raise InputError(path, line, f"a field of type {ftype.package}/{ftype.message} "
                                     "cannot have a default value")
    if ftype.array_size is None and not ftype.is_sequence:
        parse_primitive_value(ftype.primitive, text, path, line)
        return
    if not (text.startswith('[') and text.endswith(']')):
        raise InputError(path, line, f"array default '{text}' must start with '[' and end with ']'")
    if ftype.primitive in ('string', 'wstring'):
        return  # quoted elements may hold commas; rosidl checks them, nothing here needs it
    elements = [e.strip() for e in text[1:-1].split(',')] if text[1:-1].strip() else []
    count = len(elements)
    if ftype.array_size is not None and count != ftype.array_size:
        raise InputError(path, line, f'array default has {count} elements, not {ftype.array_size}')
    if ftype.sequence_bound is not None and count > ftype.sequence_bound:
        raise InputError(path, line, f'array default has {count} elements, more than {ftype.sequence_bound}')
    for element in elements:
        parse_primitive_value(ftype.primitive, element, path, line)


def read_packages(roots: List[str]) -> Dict[str, List[Message]]:
    """Every <root>/<pkg>/msg/*.msg, by package, each package's messages by name."""
    packages: Dict[str, List[Message]] = {}
    where: Dict[str, str] = {}
    for root in roots:
        if not os.path.isdir(root):
            raise InputError(root, None, 'is not a folder of packages')
        for package in sorted(os.listdir(root)):
            msg_dir = os.path.join(root, package, 'msg')
            files = sorted(f for f in os.listdir(msg_dir) if f.endswith('.msg')) if os.path.isdir(msg_dir) else []
            if not files:
                continue
            if not PACKAGE_NAME.match(package):
                raise InputError(msg_dir, None, f"'{package}' is not a valid package name")
            if package in packages:
                raise InputError(msg_dir, None, f'package {package} is also in {where[package]}')
            where[package] = msg_dir
            packages[package] = [parse_msg(os.path.join(msg_dir, f), package) for f in files]
    resolve_types(packages)
    return packages


def resolve_types(packages: Dict[str, List[Message]]) -> None:
    """Every message a field names must be one of the packages' messages."""
    known = {(m.package, m.name) for msgs in packages.values() for m in msgs}
    for msgs in packages.values():
        for msg in msgs:
            for ftype, _, line in msg.fields:
                if ftype.primitive is not None:
                    continue
                if ftype.message == 'Header' and ftype.package == msg.package and (msg.package, 'Header') not in known:
                    ftype.package = 'std_msgs'
                if (ftype.package, ftype.message) not in known:
                    raise InputError(msg.path, line, f"unknown type '{ftype.package}/{ftype.message}' "
                                                     "(not a primitive, not in any message folder given)")


def dependency_order(msgs: List[Message]) -> List[Message]:
    """The package's messages, each after those of the same package it uses (IDL needs a
    type declared before it is used), otherwise by name."""
    by_name = {m.name: m for m in msgs}
    ordered: List[Message] = []
    state: Dict[str, str] = {}

    def visit(msg: Message) -> None:
        if state.get(msg.name) == 'done':
            return
        if state.get(msg.name) == 'visiting':
            raise InputError(msg.path, 1, f'{msg.package}/{msg.name} contains itself')
        state[msg.name] = 'visiting'
        for package, name in msg.dependencies():
            if package == msg.package:
                visit(by_name[name])
        state[msg.name] = 'done'
        ordered.append(msg)

    for msg in sorted(msgs, key=lambda m: m.name):
        visit(msg)
    return ordered


def package_idl(package: str, msgs: List[Message]) -> str:
    """The package's DDS IDL file: rosidl_generator_dds_idl's msg.idl.em for every message,
    in one file with one include per other package used."""
    deps = sorted({p for m in msgs for p, _ in m.dependencies() if p != package})
    guard = f'__{package}__msg__idl__'
    out = [f'// generated by tests/dds/rosidl_dds_idl.py from {package}/msg/*.msg:',
           '// the DDS IDL rosidl_generator_dds_idl makes from them, one file per package',
           f'#ifndef {guard}', f'#define {guard}', '']
    out += [f'#include "{dep}.idl"' for dep in deps]
    if deps:
        out.append('')
    out += [f'module {package} {{ module msg {{ module dds_ {{', '']
    for msg in dependency_order(msgs):
        constants = msg.idl_constants()
        if constants:
            out.append(f'module {msg.name}{CONSTANT_MODULE_SUFFIX} {{')
            out += [f'  const {c.type} {c.name} = {literal(c.value)};' for c in constants]
            out.append('};')
        out.append(f'struct {msg.name}{NAME_SUFFIX} {{')
        for member in msg.members():
            # msg.idl.em puts a space between two closing '>' (`sequence<string<5> >`).
            out.append(f'  {re.sub(r">>$", "> >", member.type)} {member.name}'
                       + ''.join(f'[{d}]' for d in member.dims) + ';')
        out += ['};', '']
    out += ['}; }; };', '', f'#endif  // {guard}', '']
    return '\n'.join(out)


# ---------------------------------------------------------------------------------------
# Reading the project's IDL: the subset rosidl_generator_dds_idl writes (modules, structs,
# constants, sequences, arrays, bounded strings). Comments, whitespace and preprocessor
# lines (#include, include guards) are skipped; annotations are skipped too (extensibility
# is idlc's -x, the same for every type).

TOKEN = re.compile(r'''
    (?P<space>\s+)
  | (?P<comment>//[^\n]*|/\*.*?\*/)
  | (?P<string>"(?:[^"\\\n]|\\.)*")
  | (?P<char>'(?:[^'\\\n]|\\.)')
  | (?P<number>(?:0[xX][0-9a-fA-F]+|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)[lLuUdD]*)
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<scope>::)
  | (?P<punct>[{}();:<>,\[\]=@+\-])
''', re.VERBOSE | re.DOTALL)

UNSIGNED_SUFFIXES = {'short', 'long'}
BASE_TYPES = {'boolean', 'octet', 'char', 'wchar', 'short', 'long', 'float', 'double',
              'int8', 'uint8', 'int16', 'uint16', 'int32', 'uint32', 'int64', 'uint64'}
INTEGER_LITERAL = re.compile(r'^(0[xX][0-9a-fA-F]+|\d+)[lLuU]*$')


def integer_literal(text: str) -> int:
    """An IDL integer literal: decimal, 0x hexadecimal or 0 octal (IDL 4.2, 7.2.6.1)."""
    digits = text.rstrip('lLuU')
    if digits[:2] in ('0x', '0X'):
        return int(digits, 16)
    return int(digits, 8) if len(digits) > 1 and digits[0] == '0' else int(digits)


def tokenize(path: str, text: str) -> List[Tuple[str, str, int]]:
    """(kind, text, line) of every token, skipping comments and preprocessor lines."""
    tokens = []
    # A preprocessor directive is a line whose first non-blank character is '#'.
    text = re.sub(r'(?m)^[ \t]*#[^\n]*', lambda m: ' ' * len(m.group(0)), text)
    pos, line = 0, 1
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m:
            raise InputError(path, line, f"unexpected character {text[pos]!r}")
        kind = m.lastgroup
        if kind not in ('space', 'comment'):
            tokens.append((kind, m.group(0), line))
        line += m.group(0).count('\n')
        pos = m.end()
    return tokens


@dataclass
class IdlFile:
    """What an IDL file defines, by scoped name: ('pkg', 'msg', 'dds_', 'Name_')."""
    structs: Dict[Tuple[str, ...], List[Member]] = field(default_factory=dict)
    constants: Dict[Tuple[str, ...], List[Constant]] = field(default_factory=dict)  # by module
    order: List[Tuple[str, ...]] = field(default_factory=list)  # the structs, in file order


class IdlParser:
    """A recursive-descent reader of the IDL subset above."""

    def __init__(self, path: str, text: str):
        self.path = path
        self.tokens = tokenize(path, text)
        self.pos = 0
        self.result = IdlFile()

    # -- tokens
    def peek(self, offset: int = 0) -> Tuple[str, str, int]:
        index = self.pos + offset
        if index < len(self.tokens):
            return self.tokens[index]
        return ('end', '', self.tokens[-1][2] if self.tokens else 1)

    def error(self, message: str) -> InputError:
        return InputError(self.path, self.peek()[2], message)

    def take(self, expected: Optional[str] = None, kind: Optional[str] = None) -> str:
        tkind, text, _ = self.peek()
        if (expected is not None and text != expected) or (kind is not None and tkind != kind):
            want = f"'{expected}'" if expected else kind
            raise self.error(f"expected {want}, found '{text or 'the end of the file'}'")
        self.pos += 1
        return text

    def accept(self, text: str) -> bool:
        if self.peek()[1] == text:
            self.pos += 1
            return True
        return False

    # -- grammar
    def parse(self) -> IdlFile:
        self.definitions(scope=())
        if self.peek()[0] != 'end':
            raise self.error(f"unexpected '{self.peek()[1]}'")
        return self.result

    def definitions(self, scope: Tuple[str, ...]) -> None:
        while self.peek()[0] != 'end' and self.peek()[1] != '}':
            self.skip_annotations()
            keyword = self.peek()[1]
            if keyword == 'module':
                self.take('module')
                name = self.take(kind='ident')
                self.take('{')
                self.definitions(scope + (name,))
                self.take('}')
                self.take(';')
            elif keyword == 'struct':
                self.struct(scope)
            elif keyword == 'const':
                self.constant(scope)
            elif keyword == ';':
                self.take(';')
            else:
                raise self.error(f"'{keyword}' is not read by this comparison (modules, structs "
                                 "and constants only)")

    def skip_annotations(self) -> None:
        while self.accept('@'):
            self.take(kind='ident')
            if self.accept('('):
                depth = 1
                while depth:
                    text = self.take()
                    depth += {'(': 1, ')': -1}.get(text, 0)

    def struct(self, scope: Tuple[str, ...]) -> None:
        self.take('struct')
        name = self.take(kind='ident')
        if self.accept(';'):
            return  # a forward declaration
        if self.peek()[1] == ':':
            raise self.error('struct inheritance is not read by this comparison')
        self.take('{')
        scoped = scope + (name,)
        if scoped in self.result.structs:
            raise self.error(f"struct {'::'.join(scoped)} is defined twice")
        members: List[Member] = []
        while not self.accept('}'):
            self.skip_annotations()
            type_text = self.type_spec(scope)
            while True:
                member = Member(type_text, self.take(kind='ident'))
                while self.accept('['):
                    member.dims.append(self.integer())
                    self.take(']')
                members.append(member)
                if not self.accept(','):
                    break
            self.take(';')
        self.take(';')
        self.result.structs[scoped] = members
        self.result.order.append(scoped)

    def constant(self, scope: Tuple[str, ...]) -> None:
        self.take('const')
        type_text = self.type_spec(scope)
        name = self.take(kind='ident')
        self.take('=')
        value = self.value()
        self.take(';')
        self.result.constants.setdefault(scope, []).append(Constant(type_text, name, value))

    def type_spec(self, scope: Tuple[str, ...]) -> str:
        """A type, canonical: 'unsigned long', 'string<10>', 'sequence<T, 5>', 'a::b::C_'."""
        kind, text, _ = self.peek()
        if text == 'sequence':
            self.take('sequence')
            self.take('<')
            element = self.type_spec(scope)
            bound = f', {self.integer()}' if self.accept(',') else ''
            self.take('>')
            return f'sequence<{element}{bound}>'
        if text in ('string', 'wstring'):
            self.take()
            if self.accept('<'):
                bound = self.integer()
                self.take('>')
                return f'{text}<{bound}>'
            return text
        if text == 'unsigned':
            self.take()
            word = self.take(kind='ident')
            if word not in UNSIGNED_SUFFIXES:
                raise self.error(f"'unsigned {word}' is not an IDL type")
            if word == 'long' and self.accept('long'):
                return 'unsigned long long'
            return f'unsigned {word}'
        if text == 'long':
            self.take()
            if self.accept('long'):
                return 'long long'
            if self.accept('double'):
                return 'long double'
            return 'long'
        if text in BASE_TYPES:
            self.take()
            return text
        if kind == 'ident' or text == '::':
            return self.scoped_name(scope)
        raise self.error(f"expected a type, found '{text or 'the end of the file'}'")

    def scoped_name(self, scope: Tuple[str, ...]) -> str:
        """A type's fully scoped name. A relative name is looked up as IDL does, from the
        innermost scope out, among this file's structs; a name that is not there (a type
        from an included file) is taken as written."""
        absolute = self.accept('::')
        parts = [self.take(kind='ident')]
        while self.accept('::'):
            parts.append(self.take(kind='ident'))
        if not absolute:
            for depth in range(len(scope), 0, -1):
                candidate = scope[:depth] + tuple(parts)
                if candidate in self.result.structs:
                    return '::'.join(candidate)
        return '::'.join(parts)

    def integer(self) -> int:
        kind, text, _ = self.peek()
        if kind != 'number' or not INTEGER_LITERAL.match(text):
            raise self.error(f"expected an integer, found '{text}'")
        self.take()
        return integer_literal(text)

    def value(self):
        """A constant's value: an optionally signed number, TRUE/FALSE, a string or a char."""
        sign = -1 if self.accept('-') else 1
        if sign == 1:
            self.accept('+')
        kind, text, _ = self.peek()
        self.take()
        if kind == 'number':
            if INTEGER_LITERAL.match(text):
                return sign * integer_literal(text)
            return sign * float(text.rstrip('dD'))
        if sign == 1 and text in ('TRUE', 'FALSE'):
            return text == 'TRUE'
        if sign == 1 and kind == 'string':
            return bytes(text[1:-1], 'utf-8').decode('unicode_escape')
        if sign == 1 and kind == 'char':
            return ord(bytes(text[1:-1], 'utf-8').decode('unicode_escape'))
        raise InputError(self.path, self.tokens[self.pos - 1][2], f"'{text}' is not a constant value")


# ---------------------------------------------------------------------------------------
# Comparing.

def same_value(a, b) -> bool:
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))
    return a == b


def compare_lists(what: str, label: str, expected: list, got: list, same) -> List[str]:
    """One line per position where the two lists differ."""
    lines = []
    for index in range(max(len(expected), len(got))):
        e = expected[index] if index < len(expected) else None
        g = got[index] if index < len(got) else None
        if e is not None and g is not None and same(e, g):
            continue
        e_text = f"'{e}'" if e is not None else 'nothing'
        g_text = f"'{g}'" if g is not None else 'nothing'
        lines.append(f'{what}: {label} {index + 1}: expected {e_text} got {g_text}')
    return lines


def compare_package(package: str, msgs: List[Message], idl_path: str) -> Tuple[List[str], int]:
    """The differences between what rosidl makes of the package and idl_path, and the
    number of structs that agree."""
    if not os.path.isfile(idl_path):
        return [f'{package}: {idl_path} does not exist'], 0
    try:
        with open(idl_path, encoding='utf-8') as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(idl_path, 1, f'cannot read: {e}') from None
    idl = IdlParser(idl_path, text).parse()

    differences: List[str] = []
    agreeing = 0
    scope = (package, 'msg', 'dds_')
    expected_names = set()
    for msg in sorted(msgs, key=lambda m: m.name):
        what = f'{package}/{msg.name}'
        struct = scope + (msg.name + NAME_SUFFIX,)
        constants_module = scope + (msg.name + CONSTANT_MODULE_SUFFIX,)
        expected_names.add(struct)
        expected_names.add(constants_module)
        if struct not in idl.structs:
            differences.append(f'{what}: struct {"::".join(struct)} is not in {idl_path}')
            continue
        lines = compare_lists(what, 'field', [str(m) for m in msg.members()],
                              [str(m) for m in idl.structs[struct]], lambda a, b: a == b)
        lines += compare_lists(what, 'constant', msg.idl_constants(),
                               idl.constants.get(constants_module, []),
                               lambda a, b: (a.type, a.name) == (b.type, b.name) and same_value(a.value, b.value))
        differences += lines
        agreeing += not lines

    # What the file has and no .msg makes: another struct, constants of no message.
    for name in idl.order:
        if name not in expected_names:
            differences.append(f'{package}: {idl_path} has struct {"::".join(name)}, '
                               f'which no {package}/msg/*.msg makes')
    for name, constants in idl.constants.items():
        if name not in expected_names:
            differences.append(f'{package}: {idl_path} has constants {"::".join(name)} '
                               f'({", ".join(c.name for c in constants)}), which no {package}/msg/*.msg makes')
    return differences, agreeing


# ---------------------------------------------------------------------------------------

class OneLineArgumentParser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write(f'{self.prog}: {message} (see --help)\n')
        sys.exit(2)


def main(argv: List[str]) -> int:
    parser = OneLineArgumentParser(
        prog='rosidl_dds_idl.py', description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument('--compare', nargs='+', metavar='MSG_ROOT',
                      help='compare the IDL in --idl-dir with what rosidl makes of these packages')
    mode.add_argument('--generate', nargs='+', metavar='MSG_ROOT',
                      help='write <pkg>.idl for these packages into --out')
    parser.add_argument('--idl-dir', metavar='DIR', help='the IDL files to compare (--compare)')
    parser.add_argument('--out', metavar='DIR', help='where to write the IDL files (--generate)')
    args = parser.parse_args(argv)
    if args.compare and not args.idl_dir:
        parser.error('--compare needs --idl-dir')
    if args.generate and not args.out:
        parser.error('--generate needs --out')

    try:
        packages = read_packages(args.compare or args.generate)
        if not packages:
            raise InputError((args.compare or args.generate)[0], None, 'no <pkg>/msg/*.msg under the folders given')
        if args.generate:
            os.makedirs(args.out, exist_ok=True)
            for package, msgs in sorted(packages.items()):
                with open(os.path.join(args.out, package + '.idl'), 'w', encoding='utf-8') as f:
                    f.write(package_idl(package, msgs))
            return 0
        differences: List[str] = []
        agreeing = 0
        for package, msgs in sorted(packages.items()):
            lines, count = compare_package(package, msgs, os.path.join(args.idl_dir, package + '.idl'))
            differences += lines
            agreeing += count
    except InputError as e:
        sys.stderr.write(f'{e}\n')
        return 2
    except OSError as e:
        sys.stderr.write(f'{e.filename}: {e.strerror}\n')
        return 2

    if differences:
        sys.stderr.write(''.join(line + '\n' for line in differences))
        return 1
    print(f'OK: {agreeing} structs in {len(packages)} packages agree with {args.idl_dir}')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
