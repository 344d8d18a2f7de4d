"""The gliders' visual meshes (models/meshes/make_glider_meshes.py): they are what the generator
makes, closed and outward, of the cited dimensions, drawn where the viewers look, and they change
no physics: masses, inertias, contact geoms and a flight are those of the model without them."""
import importlib.util

import mujoco
import numpy as np
import pytest

import glidersim

spec_ = importlib.util.spec_from_file_location(
    "make_glider_meshes", glidersim.repo_path("models", "meshes", "make_glider_meshes.py"))
meshes = importlib.util.module_from_spec(spec_)
spec_.loader.exec_module(meshes)

GLIDERS = sorted(meshes.FILES)
# scenes whose seabed the glider lands on in the flight below (contacts in the comparison)
SCENES = ["scenes/slocum_paper_seafloor_flat.xml", "scenes/seaglider_seafloor_slope.xml"]


def model_path(rel):
    return glidersim.repo_path("models", rel)


def compile_spec(path, without_meshes=False):
    spec = mujoco.MjSpec.from_file(path)
    if without_meshes:
        for geom in [g for g in spec.geoms if g.type == mujoco.mjtGeom.mjGEOM_MESH]:
            spec.delete(geom)
        for mesh in list(spec.meshes):
            spec.delete(mesh)
    return spec.compile()


# --- the generator ---------------------------------------------------------------------------

def test_the_models_carry_exactly_what_the_generator_makes():
    assert meshes.main(["--check"]) == 0


def test_the_generator_is_deterministic():
    for shape in meshes.SHAPES:
        assert meshes.mesh_block(shape) == meshes.mesh_block(shape)


def test_a_hand_edited_mesh_is_caught(tmp_path):
    text = open(model_path("seawing/seawing.xml")).read()
    block = meshes.mesh_block("seawing")
    assert block in text
    edited = text.replace('vertex="0.91 0 0', 'vertex="0.92 0 0', 1)
    assert edited != text
    assert meshes.splice(edited, "seawing") == text  # the check would rewrite it back


@pytest.mark.parametrize("shape", sorted(meshes.SHAPES))
def test_every_part_is_closed_outward_and_small(shape):
    total = 0
    for name, (v, f) in meshes.rounded(shape).items():
        total += len(v)
        directed = {}
        for a, b, c in f:
            for e in ((a, b), (b, c), (c, a)):
                directed[e] = directed.get(e, 0) + 1
        # every edge is shared by exactly two faces, which traverse it in opposite directions
        assert all(n == 1 for n in directed.values()), name
        assert all((b, a) in directed for a, b in directed), name
        assert meshes.signed_volume(v, f) > 0, name  # wound outward
        area = np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)
        assert area.min() > 1e-7, name  # no face collapsed by the rounding
        assert len(np.unique(v, axis=0)) == len(v), name
    assert total < 1500


# --- in the compiled models ------------------------------------------------------------------

def body_frame_vertices(model, data, geom, frame_body):
    """A mesh geom's vertices in the frame of `frame_body` (the hull)."""
    mesh = model.geom_dataid[geom]
    start, n = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
    local = model.mesh_vert[start:start + n].astype(float)
    world = local @ data.geom_xmat[geom].reshape(3, 3).T + data.geom_xpos[geom]
    rot = data.xmat[frame_body].reshape(3, 3)
    return (world - data.xpos[frame_body]) @ rot


def extents(model, name):
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    v = body_frame_vertices(model, data, model.geom(name).id, model.body("hull").id)
    return v.min(axis=0), v.max(axis=0)


# (geom, axis, low, high) in the hull frame, to 1 mm; the sources are in each model's README
SLOCUM_SIZE = [("hull_shape", 0, -0.75, 0.75),              # 1.5 m long
               ("hull_shape", 1, -0.1065, 0.1065),          # 0.213 m across
               ("hull_shape", 2, -0.1065, 0.1065),
               ("wings_shape", 1, -0.52485, 0.52485)]       # 0.213 + sqrt(7 x 0.1) m tip to tip
DIMENSIONS = {
    "slocum_paper/slocum_paper.xml": SLOCUM_SIZE,
    "slocum_calibrated/slocum_calibrated.xml": SLOCUM_SIZE,
    "template/glider_template.xml": SLOCUM_SIZE,
    "seaglider/seaglider.xml": [("hull_shape", 0, -0.9, 0.9),       # 1.8 m fairing
                                ("hull_shape", 1, -0.15, 0.15),     # 0.3 m at its widest
                                ("hull_shape", 2, -0.15, 0.15),
                                ("wings_shape", 1, -0.5, 0.5)],     # 1.0 m span
    "seawing/seawing.xml": [("hull_shape", 0, -0.91, 0.91),         # the plugin's 1.82 m hull
                            ("hull_shape", 1, -0.11, 0.11),         # and its 0.11 m radius
                            ("hull_shape", 2, -0.11, 0.11),
                            ("wings_shape", 1, -0.6, 0.6)],         # the plugin's 1.2 m span
}


@pytest.mark.parametrize("rel", GLIDERS)
def test_the_shapes_have_the_cited_dimensions(rel):
    model = glidersim.load_model(model_path(rel))
    for geom, axis, low, high in DIMENSIONS[rel]:
        lo, hi = extents(model, geom)
        assert abs(lo[axis] - low) <= 1e-3 and abs(hi[axis] - high) <= 1e-3, (geom, lo, hi)


def test_the_slocum_antenna_rises_from_the_fin_to_its_place():
    model = glidersim.load_model(model_path("slocum_paper/slocum_paper.xml"))
    lo, hi = extents(model, "rudder_shape")
    assert 0.42 <= hi[2] <= 0.42 + 0.012 + 1e-4  # the mast's top, 0.42 m above the axis
    assert lo[2] < 0.0565  # the fin's root inside the tail cone
    assert model.geom_bodyid[model.geom("rudder_shape").id] == model.body("rudder_fin").id


def test_the_seaglider_mast_trails_a_metre():
    model = glidersim.load_model(model_path("seaglider/seaglider.xml"))
    lo, hi = extents(model, "tail_shape")
    assert abs(lo[0] - (-0.82 - np.cos(np.radians(10)))) < 0.013  # its foot 8 cm inside the tail


@pytest.mark.parametrize("rel", GLIDERS)
def test_the_viewers_draw_the_meshes_and_hide_the_contact_geoms(rel):
    model = glidersim.load_model(model_path(rel))
    drawn = 0
    for g in range(model.ngeom):
        if model.geom_bodyid[g] == 0:
            continue
        touches = model.geom_contype[g] or model.geom_conaffinity[g]
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
            drawn += 1
            assert not touches and model.geom_group[g] <= 2
        elif touches:
            assert model.geom_group[g] == 3, model.geom(g).name  # MuJoCo's viewers show 0-2
        else:
            assert model.geom(g).name == "battery"  # the one other visual, inside the hull
    assert drawn == 3


# --- physics unchanged -----------------------------------------------------------------------

@pytest.mark.parametrize("rel", GLIDERS + SCENES)
def test_the_meshes_change_no_physics(rel):
    m = compile_spec(model_path(rel))
    bare = compile_spec(model_path(rel), without_meshes=True)
    assert m.nmesh == 3 and bare.nmesh == 0
    assert m.nbody == bare.nbody and m.nq == bare.nq and m.nu == bare.nu
    for field in ("body_mass", "body_inertia", "body_ipos", "body_iquat", "body_pos", "body_quat",
                  "body_subtreemass", "dof_damping", "jnt_range", "actuator_ctrlrange"):
        assert np.array_equal(getattr(m, field), getattr(bare, field)), field
    contact = [g for g in range(m.ngeom) if m.geom_contype[g] or m.geom_conaffinity[g]]
    assert [m.geom(g).name for g in contact] == [
        bare.geom(g).name for g in range(bare.ngeom)
        if bare.geom_contype[g] or bare.geom_conaffinity[g]]
    for g in contact:
        b = bare.geom(m.geom(g).name).id
        for field in ("geom_type", "geom_size", "geom_pos", "geom_quat", "geom_contype",
                      "geom_conaffinity", "geom_condim", "geom_friction", "geom_bodyid",
                      "geom_margin", "geom_rbound"):
            assert np.array_equal(getattr(m, field)[g], getattr(bare, field)[b]), field
    # a short flight: heavy, nose down, rudder over; in the scenes down onto the seabed
    final = []
    for model in (m, bare):
        data = mujoco.MjData(model)
        if model.nkey:
            mujoco.mj_resetDataKeyframe(model, data, 0)
        if "scenes" in rel:
            data.qpos[2] = -29.6  # 0.4 m over the bed at -30 m
        for name, value in (("bladder", -0.2), ("mass_x", 0.03), ("rudder", 0.2),
                            ("mass_roll", 0.3)):
            if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name) >= 0:
                data.actuator(name).ctrl = value
        contacts = 0
        while data.time < 20.0:
            mujoco.mj_step(model, data)
            contacts = max(contacts, data.ncon)
        final.append((data.qpos.copy(), data.qvel.copy(), data.act.copy(), contacts,
                      data.sensordata.copy()))
    (q1, v1, a1, c1, s1), (q2, v2, a2, c2, s2) = final
    assert np.array_equal(q1, q2) and np.array_equal(v1, v2) and np.array_equal(a1, a2)
    assert np.array_equal(s1, s2) and c1 == c2
    if "scenes" in rel:
        assert c1 > 0  # it touched the seabed
    else:
        assert q1[2] < -0.1  # it sank


# the contact geoms as they were before the meshes (their lines in the models then)
BEFORE = {
    "slocum": """
      <geom name="hull" type="capsule" size="0.107" fromto="-0.62 0 0 0.62 0 0"/>
      <geom name="wing_left" type="box" size="0.09 0.5 0.004" pos="-0.18 0.5 0" euler="0 0 -0.75"/>
      <geom name="wing_right" type="box" size="0.09 0.5 0.004" pos="-0.18 -0.5 0" euler="0 0 0.75"/>
      <body pos="-0.72 0 0.13">
        <geom name="tail_fin" type="box" size="0.08 0.004 0.09" euler="0 0.4 0"/>
      </body>""",
    "seaglider": """
      <geom name="hull" type="capsule" size="0.15" fromto="-0.75 0 0 0.75 0 0"/>
      <geom name="wing_left" type="box" size="0.1 0.5 0.004" pos="-0.1 0.5 0" euler="0 0 -0.5"/>
      <geom name="wing_right" type="box" size="0.1 0.5 0.004" pos="-0.1 -0.5 0" euler="0 0 0.5"/>""",
    "seawing": "",
}


@pytest.mark.parametrize("rel", GLIDERS)
def test_the_contact_geoms_are_those_of_before(rel):
    ref = mujoco.MjModel.from_xml_string(
        '<mujoco><compiler angle="radian"/><default><geom contype="1" conaffinity="1" '
        'condim="3" mass="0"/></default><worldbody><body name="hull"><freejoint/>'
        '<inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>'
        f'{BEFORE[meshes.FILES[rel]]}</body></worldbody></mujoco>')
    m = glidersim.load_model(model_path(rel))
    contact = [g for g in range(m.ngeom) if m.geom_contype[g] or m.geom_conaffinity[g]]
    assert len(contact) == ref.ngeom
    for g in range(ref.ngeom):
        mine = m.geom(ref.geom(g).name)
        for field in ("type", "size", "pos", "quat", "contype", "conaffinity", "condim"):
            assert np.allclose(getattr(mine, field), getattr(ref.geom(g), field), atol=1e-12), field
