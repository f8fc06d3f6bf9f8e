"""The finite-difference kernel specialised to a model's structure, generated and cached.

:func:`machdyn.integrators.fd_kernel.fd_kernel` is generic: it loops over the elements and
dispatches on their type, endpoint kinds and laws, all read from arrays. This module
writes, for one *structure*, a small Python module that

1. re-defines the three structure-dependent helpers of the kernel —
   ``assemble_forces``, ``apply_friction`` and ``start_friction`` — as straight-line
   calls, one per element, of the element functions
   :func:`machdyn.elements.assembly.element_force`,
   :func:`machdyn.elements.assembly.friction_capacity`,
   :func:`machdyn.integrators.fd_kernel.friction_step` and
   :func:`machdyn.integrators.fd_kernel.friction_start`, with the element's structure
   (type code, endpoint kinds, table/no table, contact law, squeeze film) as literals, so
   the compiler removes every branch that does not apply; and
2. contains the source of ``fd_kernel`` itself, copied verbatim (``inspect.getsource``):
   the time loop exists once, in :mod:`machdyn.integrators.fd_kernel`; here its calls of
   the three helpers resolve to the specialised ones.

No physics is written here: the element functions are the same ones the generic kernel
calls, so the specialised kernel gives the generic kernel's numbers (bit for bit: the
same floating-point operations in the same order; ``tests/test_specialise.py`` checks it
on every shipped model).

The *structure* (:func:`structure_key`) is what the generated code depends on: per element
its type, endpoint kinds, the kind of its k(s) table coordinate (or none), contact law,
squeeze film flag; per friction element the kind of its normal-force table coordinate and
which of N(s), ratio(s), normal-from-element it has; and the numbers of dofs, inputs,
couplings, external force signals and implicit dampers (bound to literals in the copied
time loop, :func:`_fold_counts`: its loops have constant trip counts). All values (stiffness, clearance, masses, table nodes, which table or
endpoint index) stay arrays, so an edited variant with the same structure runs the same
compiled code (one numba signature, like the generic kernel).

Disk cache: the generated module is written to :func:`kernel_cache_dir` (environment
``MACHDYN_KERNEL_CACHE``, default ``~/.cache/machdyn/kernels``) under a name that hashes
the structure *and* the source of the element and integrator modules (an edit of the
physics gives a new name, never a stale kernel); numba's ``cache=True`` then keeps the
machine code next to it (or under ``NUMBA_CACHE_DIR``). A new process that finds both
loads the kernel in well under a second; a new structure compiles once.
"""
from __future__ import annotations

import ast
import hashlib
import importlib.util
import inspect
import os
import sys
import tempfile
import textwrap
import threading
from pathlib import Path

from machdyn.elements import base as B

__all__ = ["structure_key", "kernel_source", "specialised_kernel", "kernel_cache_dir",
           "loaded_kernels", "kernel_signature_count", "max_kernel_signatures", "select_kernel",
           "KERNEL_CHOICES"]

#: ``simulate(kernel=...)`` / environment ``MACHDYN_KERNEL``: ``"auto"`` (the specialised
#: kernel when it is loaded or compiled on disk, else the generic one — a new structure is
#: never compiled implicitly), ``"specialised"`` (compile the structure if needed),
#: ``"generic"`` (the reference kernel)
KERNEL_CHOICES = ("auto", "specialised", "generic")

_LOCK = threading.Lock()
_KERNELS: dict = {}      # structure key -> dispatcher (this process)
_SOURCE_DIGEST = None


def kernel_cache_dir() -> Path:
    """Folder of the generated kernel modules (``MACHDYN_KERNEL_CACHE`` or
    ``~/.cache/machdyn/kernels``)."""
    env = os.environ.get("MACHDYN_KERNEL_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "machdyn" / "kernels"


def _library_digest() -> str:
    """Hash of every source the generated kernel inlines (elements/, fd_kernel, this file)."""
    global _SOURCE_DIGEST
    if _SOURCE_DIGEST is None:
        here = Path(__file__).resolve()
        files = sorted((here.parent.parent / "elements").glob("*.py")) + [
            here.parent / "fd_kernel.py", here]
        _SOURCE_DIGEST = hashlib.sha256(b"".join(p.read_bytes() for p in files)).hexdigest()
    return _SOURCE_DIGEST


def structure_key(cm) -> tuple:
    """The structure of a compiled model: what a specialised kernel is compiled for.

    Parameters
    ----------
    cm : CompiledModel

    Returns
    -------
    tuple
        One tuple per element: ``("e", type, a_kind, b_kind, k_kind, hertz, squeeze)`` for
        a non-friction element (``k_kind`` -1 for a constant k), ``("f", a_kind, n_kind,
        has_n_table, has_ratio_table, has_ref)`` for Coulomb friction; then ``("n", n_dof,
        n_in, n_cp, n_ext, n_imp)``, the sizes.
    """
    key = []
    for e in range(cm.el_type.size):
        ip = cm.el_ip[e]
        if int(cm.el_type[e]) == B.COULOMB_FRICTION:
            key.append(("f", int(cm.ea_kind[e]), int(ip[B.IP_N_COORD_KIND]),
                        bool(ip[B.IP_N_TABLE] >= 0), bool(ip[B.IP_RATIO_TABLE] >= 0),
                        bool(ip[B.IP_REF_ELEMENT] >= 0)))
        else:
            k_kind = int(ip[B.IP_K_COORD_KIND]) if ip[B.IP_K_TABLE] >= 0 else -1
            key.append(("e", int(cm.el_type[e]), int(cm.ea_kind[e]), int(cm.eb_kind[e]),
                        k_kind, int(ip[B.IP_HERTZ]), int(ip[B.IP_SQUEEZE])))
    key.append(("n", int(cm.mass.size), len(cm.model.inputs), int(cm.n_couplings),
                len(cm.ext_laws), int(cm.imp_c.size)))
    return tuple(key)


#: the kernel's size variables (``fd_kernel``'s first assignments) and where the structure
#: key's count tuple ``("n", n_dof, n_in, n_cp, n_ext, n_imp)`` holds each; ``n_ch`` follows
_COUNTS = {"n_dof": 1, "n_in": 2, "n_cp": 3, "n_ext": 4, "n_imp": 5}
#: the array each size is read from in the generic kernel (checked on entry)
_COUNT_ARRAYS = {"n_dof": "mass.shape[0]", "n_in": "in_x.shape[0]", "n_cp": "cp_master.shape[0]",
                 "n_ext": "ext_f.shape[0]", "n_imp": "imp_c.shape[0]", "n_el": "el_type.shape[0]",
                 "n_ch": "out.shape[1]"}


def _fold_counts(kernel_src, sizes) -> str:
    """``fd_kernel``'s source with its size variables (``n_dof = mass.shape[0]`` ...) bound to
    the structure's literals, so its loops over dofs, inputs, couplings, elements and output
    channels have constant trip counts (unrolled) and absent parts (external forces,
    implicit dampers) vanish; a guard on entry refuses arrays of another structure."""
    tree = ast.parse(kernel_src)
    fdef = tree.body[0]
    seen = set()
    for node in fdef.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and \
                isinstance(node.targets[0], ast.Name) and node.targets[0].id in sizes:
            name = node.targets[0].id
            if ast.unparse(node.value) != _COUNT_ARRAYS[name]:
                raise RuntimeError(f"fd_kernel's {name} is not {_COUNT_ARRAYS[name]}")
            node.value = ast.Constant(sizes[name])
            seen.add(name)
    if seen != set(sizes):
        raise RuntimeError(f"fd_kernel does not assign {sorted(set(sizes) - seen)}")
    cond = " or ".join(f"{_COUNT_ARRAYS[k]} != {v}" for k, v in sizes.items())
    guard = ast.parse(f"if {cond}:\n    raise ValueError('specialised kernel: arrays of "
                      f"another structure')").body[0]
    body = fdef.body
    i0 = 1 if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
        else 0
    fdef.body = body[:i0] + [guard] + body[i0:]
    return ast.unparse(ast.fix_missing_locations(tree))


_ARRAYS = ("w, v, xin, vin, fext, ea_idx, eb_idx, el_fp, el_ip, cp_master, cp_table, cp_c0, "
           "tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode")
_TABS = "cp_master, cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode"
_DECORATOR = 'njit(cache=True, _nrt=False, inline="always")'


class _Bind(ast.NodeTransformer):
    """Partial evaluation of an element function's source: structure arguments and the
    ``B.<NAME>`` contract constants become literals; a call of a dispatching function
    (``endpoint_state``) with a literal kind becomes a call of that kind's function."""

    def __init__(self, consts, dispatch):
        self.consts, self.dispatch = consts, dispatch

    def visit_Name(self, node):
        if isinstance(node.ctx, ast.Load) and node.id in self.consts:
            return ast.copy_location(ast.Constant(self.consts[node.id]), node)
        return node

    def visit_Attribute(self, node):
        self.generic_visit(node)
        if isinstance(node.value, ast.Name) and node.value.id == "B" and \
                isinstance(getattr(B, node.attr, None), int):
            return ast.copy_location(ast.Constant(getattr(B, node.attr)), node)
        return node

    def visit_Call(self, node):
        self.generic_visit(node)
        if isinstance(node.func, ast.Name) and node.func.id in self.dispatch and node.args \
                and isinstance(node.args[0], ast.Constant) \
                and node.args[0].value in self.dispatch[node.func.id]:  # else: a dead branch
            node.func = ast.Name(self.dispatch[node.func.id][node.args[0].value], ast.Load())
            node.args = node.args[1:]
        return node


#: per-element value arrays whose reads at literal indices are loaded once per kernel call
#: into a tuple (``fpv`` for the float array, ``ipv`` for the int ones): see :class:`_Hoist`
_HOISTED = {"el_fp": "fpv", "el_ip": "ipv", "ea_idx": "ipv", "eb_idx": "ipv"}


class _Hoist(ast.NodeTransformer):
    """Reads of the model's per-element value arrays at literal indices (``el_fp[2, 0]``,
    ``eb_idx[3]`` — literal once the structure is bound) become items of two tuples
    filled once per kernel call, ``fpv`` and ``ipv``.

    The values stay arrays passed at run time (an edited variant runs the same machine
    code); only *where* the kernel reads them changes: numba gives LLVM no aliasing
    information, so a read of ``el_fp`` after any store into the force arrays is repeated
    every step, while a tuple item stays in a register. ``slots`` maps ``(array, index)``
    to the tuple position, shared by every function of one generated module."""

    def __init__(self, slots):
        self.slots = slots

    def visit_Subscript(self, node):
        self.generic_visit(node)
        if not (isinstance(node.ctx, ast.Load) and isinstance(node.value, ast.Name)
                and node.value.id in _HOISTED):
            return node
        idx = node.slice.elts if isinstance(node.slice, ast.Tuple) else [node.slice]
        if not all(isinstance(i, ast.Constant) and isinstance(i.value, int) for i in idx):
            return node
        arr = node.value.id
        key = (arr, tuple(i.value for i in idx))
        tup = self.slots.setdefault(_HOISTED[arr], {})
        pos = tup.setdefault(key, len(tup))
        return ast.copy_location(ast.Subscript(ast.Name(_HOISTED[arr], ast.Load()),
                                               ast.Constant(pos), ast.Load()), node)


def _hoisted_tuples(slots) -> str:
    """The kernel's statements that fill ``fpv`` and ``ipv`` (see :class:`_Hoist`)."""
    lines = []
    for name, dummy in (("fpv", "0.0"), ("ipv", "0")):
        items = sorted(slots.get(name, {}).items(), key=lambda kv: kv[1])
        reads = [f"{arr}[{', '.join(str(i) for i in idx)}]" for (arr, idx), _ in items]
        lines.append(f"{name} = ({', '.join(reads or [dummy])},)")
    return "\n".join(lines)


def _bound(fn, name, slots=None, **consts) -> str:
    """Source of ``fn`` (an element function) with the arguments ``consts`` bound to
    literals, renamed ``name``: numba prunes the branches that do not apply before it
    inlines anything (so a specialised kernel compiles in seconds). With ``slots`` (a
    dict), its value reads at literal indices come from the tuples ``fpv, ipv`` (extra
    last arguments, :class:`_Hoist`)."""
    from machdyn.elements.assembly import ENDPOINT_FUNCTIONS
    tree = ast.parse(textwrap.dedent(inspect.getsource(fn.py_func)))
    fdef = tree.body[0]
    fdef.name = name
    fdef.args.args = [a for a in fdef.args.args if a.arg not in consts]
    fdef.decorator_list = [ast.parse(_DECORATOR).body[0].value]
    body = fdef.body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        fdef.body = body[1:]  # the docstring stays with the original
    tree = _Bind(consts, {"endpoint_state": ENDPOINT_FUNCTIONS}).visit(tree)
    if slots is not None:
        tree = _Hoist(slots).visit(tree)
        fdef.args.args += [ast.arg("fpv"), ast.arg("ipv")]
    return ast.unparse(ast.fix_missing_locations(tree))


_HELPERS = ("assemble_forces", "apply_friction", "start_friction")


def _pass_hoisted(kernel_src, slots) -> str:
    """The copied time loop with ``fpv, ipv`` filled on entry and passed to the three
    structure helpers (:class:`_Hoist`)."""
    tree = ast.parse(kernel_src)
    fdef = tree.body[0]

    class _Calls(ast.NodeTransformer):
        def visit_Call(self, node):
            self.generic_visit(node)
            if isinstance(node.func, ast.Name) and node.func.id in _HELPERS:
                node.args += [ast.Name("fpv", ast.Load()), ast.Name("ipv", ast.Load())]
            return node

    tree = _Calls().visit(tree)
    _call_start_assembly(fdef)
    body = fdef.body
    i0 = 1 if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
        else 0
    fdef.body = body[:i0] + ast.parse(_hoisted_tuples(slots)).body + body[i0:]
    return ast.unparse(ast.fix_missing_locations(tree))


def _call_start_assembly(fdef):
    """In the copied time loop, the one call of ``assemble_forces`` outside the time loop
    (the initial acceleration, a statement of its own) calls ``assemble_forces_start``
    instead: the same function compiled as a call, not inlined. numba's inliner copies the
    whole straight-line assembly into the loop for every call site (a copy whose cost
    grows with the square of its size); once per run, a call costs nothing, and the
    structure compiles in about half the time. Same operations in the same order: the
    same numbers."""
    calls = [st for st in fdef.body if isinstance(st, ast.Expr) and isinstance(st.value, ast.Call)
             and isinstance(st.value.func, ast.Name) and st.value.func.id == "assemble_forces"]
    if len(calls) != 1:
        raise RuntimeError("fd_kernel has no single initial assemble_forces(...) statement")
    calls[0].value.func.id = "assemble_forces_start"


def kernel_source(key) -> str:
    """Python source of the module of the kernel specialised to structure ``key``."""
    from machdyn.elements import assembly
    generic = importlib.import_module("machdyn.integrators.fd_kernel")
    funcs, forces, caps, fric, start = [], [], [], [], []
    counts = [el for el in key if el[0] == "n"]
    key = [el for el in key if el[0] != "n"]
    slots = {} if counts else None      # hoisting comes with the sized structure key
    hv = "" if slots is None else ", fpv, ipv"
    for e, el in enumerate(key):
        if el[0] == "e":
            _, typ, a_kind, b_kind, k_kind, hertz, squeeze = el
            funcs.append(_bound(assembly.element_force, f"element_force_{e}", slots, e=e, typ=typ,
                                a_kind=a_kind, b_kind=b_kind, k_kind=k_kind, hertz=hertz,
                                squeeze=squeeze))
            forces.append(f"    pe, pd, pp, en = element_force_{e}({_ARRAYS},\n"
                          f"        Q, R, F, state{hv})\n"
                          f"    p_ext += pe\n    p_diss += pd\n    p_par += pp\n    energy += en")
        else:
            _, a_kind, n_kind, has_n, has_r, has_ref = el
            funcs.append(_bound(assembly.friction_capacity, f"friction_capacity_{e}", slots, e=e,
                                a_kind=a_kind, n_kind=n_kind, has_n_table=has_n, has_ratio_table=has_r,
                                has_ref=has_ref))
            funcs.append(_bound(generic.friction_step, f"friction_step_{e}", slots, e=e,
                                a_kind=a_kind))
            funcs.append(_bound(generic.friction_start, f"friction_start_{e}", slots, e=e,
                                a_kind=a_kind))
            caps.append(f"    friction_capacity_{e}(w, v, xin, vin, ea_idx, eb_idx, el_fp, el_ip,\n"
                        f"        {_TABS}, F, capacity{hv})")
            fric.append(f"    p_d = friction_step_{e}(k, dt, dt2, inv2dt, mass, w, wm1, v, "
                        f"in_v, ea_idx,\n        eb_idx, Q, R, F, state, cap, p_d{hv})")
            start.append(f"    friction_start_{e}(v_init, in_v, ea_idx, eb_idx, Q, cap{hv})")
    kernel = inspect.getsource(generic.fd_kernel.py_func)
    if slots is not None:
        kernel = _pass_hoisted(kernel, slots)
    if counts:
        from machdyn.integrators.fd_kernel import channel_count
        c = counts[0]
        sizes = {name: c[i] for name, i in _COUNTS.items()}
        sizes["n_el"] = len(key)
        sizes["n_ch"] = channel_count(sizes["n_dof"], sizes["n_cp"], sizes["n_el"],
                                      sizes["n_in"])
        kernel = _fold_counts(kernel, sizes)    # its entry guard comes first
    desc = "\n".join(f"#   element {e}: {el}" for e, el in enumerate(key)) or "#   (no elements)"
    desc += "".join(f"\n#   sizes (n_dof, n_in, n_cp, n_ext, n_imp): {c[1:]}" for c in counts)
    nl = "\n"
    elements = "\n\n\n".join(funcs)
    assembly_src = "\n".join([
        "def assemble_forces(w, v, xin, vin, fext,",
        "                    el_type, ea_kind, ea_idx, eb_kind, eb_idx, el_fp, el_ip,",
        "                    cp_master, cp_table, cp_c0,",
        "                    tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode,",
        f"                    Q, R, F, state, capacity{hv}):",
        "    clear_forces(Q, R, F, state, capacity)",
        "    p_ext = 0.0", "    p_diss = 0.0", "    p_par = 0.0", "    energy = 0.0",
        nl.join(forces) or "    pass",
        nl.join(caps) or "    pass",
        "    return p_ext, p_diss, p_par, energy"])
    # the loop's assembly is inlined; the start's (once per run) is called: _call_start_assembly
    assembly_start = "@njit(cache=True, _nrt=False)\n" + assembly_src.replace(
        "def assemble_forces(", "def assemble_forces_start(", 1).replace(
        "\n                    ", "\n                          ")
    assembly_src = "@njit(cache=True, _nrt=False, inline=\"always\")\n" + assembly_src
    return f'''"""machdyn FD kernel specialised to one model structure (generated, do not edit).

Written by machdyn.integrators.specialise from the structure below: the element functions
of machdyn.elements with their structure bound to literals, the straight-line assembly of
this structure, and the verbatim source of machdyn.integrators.fd_kernel.fd_kernel (the
time loop), whose helper calls resolve to the specialised versions defined here.
"""
{desc}
import importlib

from numba import njit

_generic = importlib.import_module("machdyn.integrators.fd_kernel")
_assembly = importlib.import_module("machdyn.elements.assembly")
for _mod in (_assembly, _generic):   # the names the copied functions use
    globals().update({{k: v for k, v in vars(_mod).items()
                      if not k.startswith("__") and k not in
                      ("assemble_forces", "apply_friction", "start_friction", "fd_kernel")}})


{elements}


{assembly_src}

{assembly_start}


@njit(cache=True, _nrt=False, inline="always")
def apply_friction(k, dt, dt2, inv2dt, mass, w, wm1, v, in_v, el_type, ea_kind, ea_idx,
                   eb_idx, Q, R, F, state, cap, p_d{hv}):
{nl.join(fric) or "    pass"}
    return p_d


@njit(cache=True, _nrt=False, inline="always")
def start_friction(v_init, in_v, el_type, ea_kind, ea_idx, eb_idx, Q, cap{hv}):
{nl.join(start) or "    pass"}


{kernel}'''


def _module_name(key) -> str:
    h = hashlib.sha256((repr(key) + _library_digest()).encode()).hexdigest()[:20]
    return f"machdyn_fdk_{h}"


def specialised_kernel(cm):
    """The compiled kernel specialised to the structure of ``cm`` (same call as ``fd_kernel``).

    Looked up in this process, else loaded from the disk cache (generated there first if
    absent); numba compiles it on its first call unless its machine code is cached.

    Parameters
    ----------
    cm : CompiledModel

    Returns
    -------
    numba dispatcher
        Called exactly like :func:`machdyn.integrators.fd_kernel.fd_kernel`.
    """
    key = structure_key(cm)
    kern = _KERNELS.get(key)
    if kern is not None:
        return kern
    with _LOCK:
        kern = _KERNELS.get(key)
        if kern is not None:
            return kern
        name = _module_name(key)
        path = _folder() / f"{name}.py"
        src = kernel_source(key)
        if not path.exists() or path.read_text() != src:
            _write_atomic(path, src)
        kern = _import(name, path)
        _KERNELS[key] = kern
        return kern


def _folder() -> Path:
    """:func:`kernel_cache_dir`, or a per-user folder under the temp dir if that one cannot
    be written (a read-only home on CI)."""
    folder = kernel_cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        if os.access(folder, os.W_OK):
            return folder
    except OSError:
        pass
    folder = Path(tempfile.gettempdir()) / f"machdyn-kernels-{os.getuid()}"
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def _write_atomic(path, text):
    tmp = path.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)  # atomic: concurrent processes never see half a file


def _import(name, path):
    """Import the generated module ``path`` as ``name`` (registered in ``sys.modules``: numba
    rebuilds a cached kernel's environment by importing its module by name); its
    ``fd_kernel``."""
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod.fd_kernel


def _marker(key) -> Path:
    return _folder() / f"{_module_name(key)}.compiled"


def select_kernel(cm, choice=None):
    """The kernel ``simulate`` runs for ``cm``: see :data:`KERNEL_CHOICES`.

    Parameters
    ----------
    cm : CompiledModel
    choice : str, optional
        Default: environment ``MACHDYN_KERNEL``, else ``"auto"``.

    Returns
    -------
    (dispatcher, str)
        The kernel and ``"specialised"`` or ``"generic"``.
    """
    from machdyn.errors import MachdynInputError
    from machdyn.integrators.fd_kernel import fd_kernel
    choice = choice or os.environ.get("MACHDYN_KERNEL") or "auto"
    if choice not in KERNEL_CHOICES:
        raise MachdynInputError(f"unknown kernel {choice!r}", field="kernel",
                                fix=f"use one of {', '.join(KERNEL_CHOICES)}")
    if choice == "generic":
        return fd_kernel, "generic"
    key = structure_key(cm)
    if choice == "auto" and key not in _KERNELS and not _marker(key).exists():
        return fd_kernel, "generic"
    return specialised_kernel(cm), "specialised"


def mark_compiled(cm):
    """Record on disk that the structure of ``cm`` has been compiled (numba cached it), so
    ``"auto"`` uses it in later processes."""
    m = _marker(structure_key(cm))
    if not m.exists():
        try:
            m.write_text("numba cache written\n")
        except OSError:
            pass


def loaded_kernels() -> dict:
    """The specialised kernels of this process, by structure key."""
    return dict(_KERNELS)


def max_kernel_signatures() -> int:
    """The most compiled signatures of any kernel of this process (generic and specialised):
    1 when no edit of values ever recompiled anything (0 before the first run)."""
    from machdyn.integrators.fd_kernel import fd_kernel
    return max([len(fd_kernel.signatures)] + [len(k.signatures) for k in _KERNELS.values()])


def kernel_signature_count() -> int:
    """Compiled signatures of the generic kernel plus every specialised one of this
    process (each should have exactly one: values never change a signature)."""
    from machdyn.integrators.fd_kernel import fd_kernel
    return len(fd_kernel.signatures) + sum(len(k.signatures) for k in _KERNELS.values())
