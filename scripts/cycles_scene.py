# Builds a hashire scene JSON (docs/geometry.md) in Blender and renders it with Cycles, as close
# to what `hashire render-geometry` computes as Cycles allows. Used by scripts/bench-vs-cycles.sh;
# run it as
#   blender -b --factory-startup --python-exit-code 1 --python scripts/cycles_scene.py -- SCENE.json OUT.exr \
#       [--width 1280] [--height 720] [--spp 16] [--bounces 1] [--threads 2] [--seed 0] \
#       [--adaptive-threshold 0] [--adaptive-min-samples 0] [--world-mis] [--chord-error-px 0.05] [--save-blend FILE.blend]
# It prints one line "CYCLES_TIMING build_s=... render_s=..." (scene build, then render and write).
#
# What it matches, and how (each point checked against the hashire sources named):
# - Axes: hashire is Y-up, Blender Z-up. A hashire point (x, y, z) is Blender (x, -z, y): a proper
#   rotation, so handedness, normals and the checker's phase carry over.
# - Capsules (renderer/traceable_scene.cpp: Embree round linear curves, exact) become smooth-shaded
#   meshes: a cylinder and two hemispheres, with the segment count chosen from the radius so that
#   the polygon's chord error stays under --chord-error-px of a pixel at the render's scale. At
#   the default 0.05 px the silhouettes match; the shading along the sun's terminator on thin
#   limbs still shows the facets (smooth normals on flat faces): up to 0.05 in radiance (about
#   10 %) on a strip a pixel wide, measured at 320x180. 0.002 px cuts the largest difference
#   there by 3x, at many more triangles for Cycles.
# - Ground (renderer/shading.h SurfaceAlbedo): y = 0, albedo when floor(x/s) + floor(z/s) is even,
#   checker_albedo when odd, computed with math nodes on world position (z = -Blender Y).
#   hashire's plane is infinite; here it is a square of kGroundHalfSize around the target.
# - Materials: Diffuse BSDF (roughness 0: Lambertian) with the linear albedo.
# - Sun (renderer/shading.h Sunlight): a Blender Sun with the same direction and angular diameter;
#   strength = the irradiance on a surface facing it (Cycles' sun strength is W/m² on a
#   perpendicular surface, as hashire's irradiance is). bench-vs-cycles.sh checks this on a flat
#   sunlit patch of ground.
# - Sky (renderer/shading.h Skylight): horizon + (zenith - horizon) * clamp(dir.y, 0, 1), from the
#   world's Generated texture coordinate (the view direction), Z-up.
# - Bounces (renderer/integrator.cpp): hashire's "N bounces" samples the sun at path vertices
#   0..N and picks up the sky only where one of the N bounce rays escapes (it never samples the
#   sky), so with N = 1 the sky reaches the camera off one surface and the sun off one or two.
#   Cycles' max_bounces = N samples lights at vertices 0..N too, but it also traces the BSDF ray of
#   vertex N and adds whatever emission that ray finds: sky off N+1 surfaces, 15 % more light on
#   the body's shaded side at N = 1 (measured on the trunk). So the world's strength is 1 only
#   for the camera's rays and the first N bounce rays (a Light Path node), and the world is not
#   sampled as a light (sampling method 'NONE'), so that only BSDF rays find it, as in hashire:
#   the same paths. --world-mis instead keeps Cycles' own world sampling and no depth mask: its
#   default light paths, with that extra light.
# - Filter (renderer/render_frame.cpp): Gaussian σ = 0.5 px. Cycles' Gaussian of width w is
#   exp(-8 v²/w²) (its table stretches the width by 3), i.e. σ = w/4: w = 4σ = 2 px.
# - Film opaque, view transform Standard, 32-bit float linear EXR, no denoising, no clamping, no
#   light threshold, adaptive sampling only if asked.

import argparse
import json
import math
import sys
import time

import bmesh
import bpy
from mathutils import Matrix, Vector

kGroundHalfSize = 2000.0  # m: a bounce ray misses it only within ~1/2000 rad of the horizon
kCameraDistance = 100.0  # m from the target towards the camera: clears any runner

# The defaults of geometry/scene_description.{h,cpp}, for fields a file may omit.
DEFAULT_MATERIALS = {
    "body": (0.62, 0.34, 0.22), "skin": (0.61, 0.45, 0.36), "shirt": (0.20, 0.33, 0.60),
    "shorts": (0.10, 0.10, 0.12), "shoe": (0.75, 0.75, 0.75), "hair": (0.05, 0.04, 0.03),
    "white": (1.0, 1.0, 1.0),
}
DEFAULT_CAMERA = {"target": (0.2, 0.9, 0.0), "azimuth_deg": -45.0, "elevation_deg": 30.0, "view_height": 2.6}
DEFAULT_SUN = {"direction": (0.45, 1.0, 0.35), "angular_diameter_deg": 3.0, "irradiance": (3.0, 2.85, 2.6)}
DEFAULT_SKY = (0.32, 0.40, 0.52)
DEFAULT_GROUND = {"enabled": True, "albedo": (0.42, 0.42, 0.40), "checker_albedo": (0.33, 0.33, 0.32), "checker_size_m": 1.0}


def to_blender(p):
    """hashire (x, y, z), Y up -> Blender (x, -z, y), Z up."""
    return Vector((p[0], -p[2], p[1]))


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(prog="cycles_scene.py")
    ap.add_argument("scene")
    ap.add_argument("output")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=720)
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--bounces", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--adaptive-threshold", type=float, default=0.0, help="0 = adaptive sampling off")
    ap.add_argument("--adaptive-min-samples", type=int, default=0, help="0 = Cycles' automatic minimum")
    ap.add_argument("--world-mis", action="store_true", help="sample the world as a light (Cycles' default)")
    ap.add_argument("--chord-error-px", type=float, default=0.05, help="largest polygon-to-circle error, in pixels")
    ap.add_argument("--save-blend", default="")
    return ap.parse_args(argv)


def resolve(scene):
    """The scene with every default filled in, as hashire reads it (geometry/scene_json.cpp)."""
    cam = dict(DEFAULT_CAMERA, **scene.get("camera", {}))
    sun = dict(DEFAULT_SUN, **scene.get("sun", {}))
    sky = scene.get("sky", {})
    if "radiance" in sky:
        zenith = horizon = tuple(sky["radiance"])
    else:
        zenith, horizon = tuple(sky.get("zenith", DEFAULT_SKY)), tuple(sky.get("horizon", DEFAULT_SKY))
    ground = dict(DEFAULT_GROUND, **scene.get("ground", {}))
    materials = dict(DEFAULT_MATERIALS)
    for name, m in scene.get("materials", {}).items():
        materials[name] = tuple(m["albedo"])
    return cam, sun, (zenith, horizon), ground, materials


def segments_for(radius, tol):
    """Segments around a circle of `radius` so that the chord error is under `tol` metres."""
    if tol >= radius:
        return 16
    return max(16, math.ceil(math.pi / math.acos(1.0 - tol / radius)))


def capsule_mesh(name, a, b, radius, tol):
    """A closed capsule along a -> b (Blender coordinates): rings of a UV sphere split at the equator
    and pulled apart by the cylinder's length. Poles are single vertices."""
    seg = segments_for(radius, tol)
    rings = max(4, seg // 4)  # per hemisphere, same angular step as around
    axis = b - a
    length = axis.length
    w = axis.normalized() if length > 0 else Vector((0, 0, 1))
    u = w.orthogonal().normalized()
    v = w.cross(u)
    bm = bmesh.new()
    verts = []
    # Ring k runs from the pole below a (k = 0) to the pole beyond b (k = 2*rings + 1).
    profile = []
    for k in range(rings + 1):  # hemisphere at a: polar angle from -90° to 0°
        t = -0.5 * math.pi + 0.5 * math.pi * k / rings
        profile.append((a, t))
    # Hemisphere at b: 0° to 90°. A sphere (a = b) starts above the equator: a second equator
    # ring would make a strip of zero-area faces.
    for k in range(0 if length > 0 else 1, rings + 1):
        t = 0.5 * math.pi * k / rings
        profile.append((b, t))
    south = bm.verts.new(a - w * radius)
    north = None
    for centre, t in profile[1:-1]:
        ring = []
        for j in range(seg):
            phi = 2.0 * math.pi * j / seg
            d = (u * math.cos(phi) + v * math.sin(phi)) * math.cos(t) + w * math.sin(t)
            ring.append(bm.verts.new(centre + d * radius))
        verts.append(ring)
    north = bm.verts.new(b + w * radius)
    for j in range(seg):
        j1 = (j + 1) % seg
        bm.faces.new((south, verts[0][j1], verts[0][j]))
        for r in range(len(verts) - 1):
            bm.faces.new((verts[r][j], verts[r][j1], verts[r + 1][j1], verts[r + 1][j]))
        bm.faces.new((verts[-1][j], verts[-1][j1], north))
    bm.normal_update()
    me = bpy.data.meshes.new(name)
    bm.to_mesh(me)
    bm.free()
    for poly in me.polygons:
        poly.use_smooth = True
    # The vertex normals are the exact ones (bmesh averages the faces around a vertex, which for
    # this symmetric grid is the radial direction); between vertices Cycles interpolates them, but
    # the shadow rays start from the flat faces: the terminator difference in the header.
    return me


def diffuse_material(name, albedo):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Color"].default_value = (*albedo, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.0
    nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    return mat


def math_node(nt, op, a, b=None):
    n = nt.nodes.new("ShaderNodeMath")
    n.operation = op
    for i, x in enumerate((a, b)):
        if x is None:
            continue
        if isinstance(x, (int, float)):
            n.inputs[i].default_value = x
        else:
            nt.links.new(x, n.inputs[i])
    return n.outputs[0]


def ground_material(ground):
    """hashire's checker: floor(x/s) + floor(z/s) even -> albedo, odd -> checker_albedo, with z = -Y."""
    mat = bpy.data.materials.new("ground")
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    geo = nt.nodes.new("ShaderNodeNewGeometry")
    sep = nt.nodes.new("ShaderNodeSeparateXYZ")
    nt.links.new(geo.outputs["Position"], sep.inputs[0])
    inv = 1.0 / ground["checker_size_m"]
    cx = math_node(nt, "FLOOR", math_node(nt, "MULTIPLY", sep.outputs["X"], inv))
    cz = math_node(nt, "FLOOR", math_node(nt, "MULTIPLY", sep.outputs["Y"], -inv))
    s = math_node(nt, "ADD", cx, cz)
    # Parity of an integer s without a modulo of uncertain sign: s - 2*floor(s/2) is 0 or 1.
    parity = math_node(nt, "SUBTRACT", s, math_node(nt, "MULTIPLY", math_node(nt, "FLOOR", math_node(nt, "MULTIPLY", s, 0.5)), 2.0))
    mix = nt.nodes.new("ShaderNodeMixRGB")
    mix.blend_type = "MIX"
    nt.links.new(parity, mix.inputs["Fac"])
    mix.inputs["Color1"].default_value = (*ground["albedo"], 1.0)
    mix.inputs["Color2"].default_value = (*ground["checker_albedo"], 1.0)
    bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Roughness"].default_value = 0.0
    nt.links.new(mix.outputs["Color"], bsdf.inputs["Color"])
    nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    return mat


def sky_world(zenith, horizon, bounces, world_mis):
    """horizon + (zenith - horizon) * clamp(dir.z, 0, 1) on the view direction (Z up)."""
    world = bpy.data.worlds.new("sky")
    world.use_nodes = True
    nt = world.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputWorld")
    coord = nt.nodes.new("ShaderNodeTexCoord")
    sep = nt.nodes.new("ShaderNodeSeparateXYZ")
    nt.links.new(coord.outputs["Generated"], sep.inputs[0])
    h = math_node(nt, "MINIMUM", math_node(nt, "MAXIMUM", sep.outputs["Z"], 0.0), 1.0)
    mix = nt.nodes.new("ShaderNodeMixRGB")
    mix.blend_type = "MIX"
    nt.links.new(h, mix.inputs["Fac"])
    mix.inputs["Color1"].default_value = (*horizon, 1.0)
    mix.inputs["Color2"].default_value = (*zenith, 1.0)
    bg = nt.nodes.new("ShaderNodeBackground")
    nt.links.new(mix.outputs["Color"], bg.inputs["Color"])
    if world_mis:
        bg.inputs["Strength"].default_value = 1.0
    else:
        # Only the camera's rays and the bounce rays of vertices 0..bounces-1 see the sky (see the
        # header): Cycles traces the BSDF ray of the last vertex too and would add the sky it
        # finds. In a background evaluation Cycles' Ray Depth counts one more than the path's
        # bounces (svm_node_light_path adds 1 for emission): 1 for a camera ray, 2 for the first
        # bounce ray (measured: a world of strength = Ray Depth lights open ground with 2x the sky).
        lp = nt.nodes.new("ShaderNodeLightPath")
        nt.links.new(math_node(nt, "LESS_THAN", lp.outputs["Ray Depth"], bounces + 1.5), bg.inputs["Strength"])
    nt.links.new(bg.outputs["Background"], out.inputs["Surface"])
    world.cycles.sampling_method = "AUTOMATIC" if world_mis else "NONE"
    return world


def build(args, scene):
    cam, sun, (zenith, horizon), ground, materials = resolve(scene)
    bs = bpy.context.scene
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    coll = bs.collection
    tol = args.chord_error_px * cam["view_height"] / args.height  # metres

    mats = {}

    def material(name):
        if name not in mats:
            mats[name] = diffuse_material(name, materials[name])
        return mats[name]

    for i, c in enumerate(scene.get("capsules", [])):
        name = c.get("name") or f"capsule{i}"
        me = capsule_mesh(name, to_blender(c["a"]), to_blender(c["b"]), c["radius"], tol)
        me.materials.append(material(c.get("material", "body")))
        coll.objects.link(bpy.data.objects.new(name, me))
    for i, s in enumerate(scene.get("spheres", [])):
        name = s.get("name") or f"sphere{i}"
        centre = to_blender(s["center"])
        me = capsule_mesh(name, centre, centre, s["radius"], tol)
        me.materials.append(material(s.get("material", "body")))
        coll.objects.link(bpy.data.objects.new(name, me))

    if ground["enabled"]:
        # Centred under the target so that the squares stay small in float at the image.
        t = to_blender(cam["target"])
        cx, cy, hs = t.x, t.y, kGroundHalfSize
        me = bpy.data.meshes.new("ground")
        me.from_pydata([(cx - hs, cy - hs, 0), (cx + hs, cy - hs, 0), (cx + hs, cy + hs, 0), (cx - hs, cy + hs, 0)], [], [(0, 1, 2, 3)])
        me.materials.append(ground_material(ground))
        coll.objects.link(bpy.data.objects.new("ground", me))

    irr = sun["irradiance"]
    if max(irr) > 0:
        strength = max(irr)
        light = bpy.data.lights.new("sun", "SUN")
        light.energy = strength
        light.color = tuple(x / strength for x in irr)
        light.angle = math.radians(sun["angular_diameter_deg"])
        light.cycles.cast_shadow = True
        obj = bpy.data.objects.new("sun", light)
        # A Blender sun shines along its local -Z: point local +Z towards the sun.
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = to_blender(sun["direction"]).normalized().to_track_quat("Z", "Y")
        coll.objects.link(obj)

    bs.world = sky_world(zenith, horizon, args.bounces, args.world_mis)

    # The camera's axes exactly as geometry/scene_description.cpp cameraAxes computes them.
    az, el = math.radians(cam["azimuth_deg"]), math.radians(cam["elevation_deg"])
    back = Vector((math.cos(el) * math.sin(az), math.sin(el), -math.cos(el) * math.cos(az))).normalized()
    up = (Vector((0, 1, 0)) - back.y * back).normalized()
    right = up.cross(back)
    rb, ub, bb = to_blender(right), to_blender(up), to_blender(back)
    target = to_blender(cam["target"])
    origin = target + bb * kCameraDistance
    m = Matrix(((rb.x, ub.x, bb.x, origin.x), (rb.y, ub.y, bb.y, origin.y), (rb.z, ub.z, bb.z, origin.z), (0, 0, 0, 1)))
    camdata = bpy.data.cameras.new("camera")
    camdata.type = "ORTHO"
    camdata.sensor_fit = "VERTICAL"  # ortho_scale is then the view's height, as view_height is
    camdata.ortho_scale = cam["view_height"]
    camdata.clip_start = 0.01
    camdata.clip_end = 10.0 * kCameraDistance
    camobj = bpy.data.objects.new("camera", camdata)
    camobj.matrix_world = m
    coll.objects.link(camobj)
    bs.camera = camobj


def settings(args):
    s = bpy.context.scene
    r = s.render
    r.engine = "CYCLES"
    r.resolution_x, r.resolution_y, r.resolution_percentage = args.width, args.height, 100
    r.pixel_aspect_x = r.pixel_aspect_y = 1.0
    r.threads_mode = "FIXED"
    r.threads = args.threads
    r.film_transparent = False
    r.use_compositing = False
    r.use_sequencer = False
    r.dither_intensity = 0.0
    r.use_persistent_data = False
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    r.image_settings.color_mode = "RGB"
    r.image_settings.exr_codec = "ZIP"
    s.view_settings.view_transform = "Standard"
    s.view_settings.look = "None"
    s.view_settings.exposure = 0.0
    s.view_settings.gamma = 1.0
    c = s.cycles
    c.device = "CPU"
    c.samples = args.spp
    c.use_adaptive_sampling = args.adaptive_threshold > 0
    if c.use_adaptive_sampling:
        c.adaptive_threshold = args.adaptive_threshold
        c.adaptive_min_samples = args.adaptive_min_samples
    c.time_limit = 0.0
    c.use_denoising = False
    c.seed = args.seed
    c.max_bounces = args.bounces
    c.diffuse_bounces = args.bounces
    c.glossy_bounces = c.transmission_bounces = c.volume_bounces = 0
    c.transparent_max_bounces = 0
    c.min_light_bounces = c.min_transparent_bounces = 0
    c.sample_clamp_direct = c.sample_clamp_indirect = 0.0
    c.light_sampling_threshold = 0.0
    c.caustics_reflective = c.caustics_refractive = False
    c.blur_glossy = 0.0
    c.pixel_filter_type = "GAUSSIAN"
    c.filter_width = 2.0  # σ = width/4 = 0.5 px, hashire's kFilterSigma
    r.filepath = args.output
    r.use_file_extension = False


def main():
    args = parse_args()
    t0 = time.perf_counter()
    with open(args.scene) as f:
        scene = json.load(f)
    build(args, scene)
    settings(args)
    if args.save_blend:
        bpy.ops.wm.save_as_mainfile(filepath=args.save_blend)
    t1 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    t2 = time.perf_counter()
    print(f"CYCLES_TIMING build_s={t1 - t0:.3f} render_s={t2 - t1:.3f}", flush=True)


if __name__ == "__main__":
    main()  # run with --python-exit-code 1, so that an exception fails the process
