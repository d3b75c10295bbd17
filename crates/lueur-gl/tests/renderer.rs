//! The renderer's ownership of GL objects, its reading of the frame's
//! render options and its writes of the uniform blocks, asked of the
//! driver: which names are live objects, which filter a texture has,
//! which pixels a frame gives.
//!
//! GL contexts are not `Send`: each test makes its own headless context
//! (Mesa's llvmpipe) on its own thread, so the object counts of one test
//! see no other test's objects.

use glam::{Mat3, Mat4, UVec2, Vec3};
use glow::HasContext;
use lueur_core::extract::{DrawItem, FrameData, LightMarker, LineVertex, TerrainDraw};
use lueur_core::settings::{Illumination, Projection, TextureFilter};
use lueur_core::{
    Camera, DrawVars, GpuMaterial, Mesh, RenderConfig, ShaderMode, Switches, Terrain, TextureId,
};
use lueur_gl::{
    DevicePreference, Headless, Offscreen, OffscreenSpec, Renderer, ShaderLibrary, Target,
    create_headless,
};
use lueur_mesh::{TextureData, shapes};

const SIZE: u32 = 64;

/// Names below this are searched for live objects; a fresh context
/// numbers its objects from 1, and these tests make far fewer.
const NAMES: u32 = 2048;

fn context() -> Headless {
    create_headless(DevicePreference::Software)
        .expect("a headless OpenGL 4.1 (or newer) core context (Mesa llvmpipe)")
}

/// Live GL objects of each kind glow can ask about.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Live {
    buffers: u32,
    textures: u32,
    programs: u32,
    shaders: u32,
    framebuffers: u32,
    renderbuffers: u32,
}

fn live(gl: &glow::Context) -> Live {
    let mut n = Live::default();
    for name in (1..NAMES).filter_map(std::num::NonZeroU32::new) {
        // SAFETY: the glIs* queries accept any name on a current context.
        unsafe {
            n.buffers += u32::from(gl.is_buffer(glow::NativeBuffer(name)));
            n.textures += u32::from(gl.is_texture(glow::NativeTexture(name)));
            n.programs += u32::from(gl.is_program(glow::NativeProgram(name)));
            n.shaders += u32::from(gl.is_shader(glow::NativeShader(name)));
            n.framebuffers += u32::from(gl.is_framebuffer(glow::NativeFramebuffer(name)));
            n.renderbuffers += u32::from(gl.is_renderbuffer(glow::NativeRenderbuffer(name)));
        }
    }
    n
}

fn checker() -> TextureData {
    let (w, h) = (8u32, 8u32);
    let pixels = (0..w * h)
        .flat_map(|i| {
            let v = if (i % w + i / w) % 2 == 0 { 255 } else { 20 };
            [v, v, v, 255]
        })
        .collect();
    TextureData {
        width: w,
        height: h,
        pixels,
    }
}

fn lit_vars(texture: bool) -> DrawVars {
    DrawVars {
        switches: Switches {
            illumination: Illumination::Phong,
            color_texture: texture,
            discard_dark: true,
            ..Switches::default()
        },
        tess_inner: 4.0,
        tess_outer: 4.0,
        ..DrawVars::default()
    }
}

/// A frame drawing `meshes` (textured with `texture`, so with the depth
/// pass), the terrain when given, the overlay's lines and a marker.
fn frame(
    meshes: &[Mesh],
    texture: Option<TextureId>,
    terrain: Option<TextureId>,
    config: RenderConfig,
) -> FrameData {
    let mut f = FrameData::default();
    f.viewport = UVec2::splat(SIZE);
    let camera = Camera {
        distance: 8.0,
        ..Camera::default()
    };
    f.view = camera.view();
    f.projection = camera.projection(Projection::Perspective, SIZE, SIZE);
    f.light_count = 1;
    f.light_source.diffuse[0] = [1.0; 4];
    f.light_source.position[0] = [0.0, 5.0, 5.0, 1.0];
    f.clear_color = [0.0, 0.0, 0.0, 1.0];
    f.config = config;
    for (slot, &mesh) in meshes.iter().enumerate() {
        f.materials.push(GpuMaterial {
            diffuse: [1.0; 4],
            ..GpuMaterial::default()
        });
        f.vars.push(lit_vars(texture.is_some()));
        f.draws.push(DrawItem {
            mesh,
            model: Mat4::IDENTITY,
            normal_matrix: Mat3::from_mat4(f.view),
            slot: slot as u32,
            mirrored: false,
            color_texture: texture,
            normal_texture: None,
            night_texture: None,
        });
    }
    if let Some(heightmap) = terrain {
        f.materials.push(GpuMaterial::default());
        f.vars.push(lit_vars(texture.is_some()));
        f.terrain = Some(TerrainDraw {
            model: Mat4::IDENTITY,
            terrain: Terrain {
                half_size: 3.0,
                patches: 2,
                height_scale: 1.0,
                heightmap,
                distance_lod: false,
            },
            slot: meshes.len() as u32,
            color_texture: texture,
            lit: true,
            mesh: lueur_core::settings::TerrainMesh::Tessellation,
        });
    }
    let color = [1.0, 0.0, 0.0, 1.0];
    f.lines = vec![
        LineVertex {
            position: [0.0; 3],
            color,
        },
        LineVertex {
            position: [1.0, 0.0, 0.0],
            color,
        },
    ];
    f.light_markers = vec![LightMarker {
        position: Vec3::new(0.0, 2.0, 0.0),
        color,
    }];
    f
}

/// Draws `frame` and reads it back.
fn picture(renderer: &mut Renderer, frame: &FrameData) -> Vec<u8> {
    let gl = std::sync::Arc::clone(renderer.gl());
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(SIZE, SIZE)).expect("target");
    renderer.render(frame, Target::Offscreen(&target));
    assert_eq!(renderer.last_error(), None);
    let px = target.read_rgba8(&gl);
    target.delete(&gl);
    px
}

fn draw(renderer: &mut Renderer, frame: &FrameData) {
    let _ = picture(renderer, frame);
}

#[test]
fn dropping_the_renderer_frees_every_gl_object_it_made() {
    let ctx = context();
    let before = live(&ctx.gl);
    let mut renderer =
        Renderer::new(std::sync::Arc::clone(&ctx.gl), ShaderLibrary::embedded()).expect("starts");
    let sphere = renderer
        .add_mesh(&shapes::sphere(1.0, 16, 8))
        .expect("mesh");
    let texture = renderer.add_texture(&checker()).expect("texture");
    let heightmap = renderer.add_heightmap(&checker()).expect("heightmap");
    renderer.enable_gpu_timer().expect("timer query");
    for mode in [ShaderMode::Uniform, ShaderMode::Specialized] {
        let config = RenderConfig {
            shader_mode: mode,
            ..RenderConfig::default()
        };
        let f = frame(&[sphere], Some(texture), Some(heightmap), config);
        draw(&mut renderer, &f);
        renderer.capture_terrain(&f).expect("terrain capture");
        renderer.capture_gouraud(&f, 0).expect("Gouraud capture");
    }
    let during = live(&ctx.gl);
    // 3 uniform buffers, lines, patches, two meshes (the marker's too) of two each.
    assert!(during.buffers >= before.buffers + 9, "{during:?}");
    // White, flat normal, the texture and the heightmap.
    assert!(during.textures >= before.textures + 4, "{during:?}");
    // Unlit, and per mode: depth, shade, terrain, the captures' two.
    assert!(during.programs >= before.programs + 9, "{during:?}");
    drop(renderer);
    assert_eq!(live(&ctx.gl), before);
}

#[test]
fn a_removed_mesh_frees_its_buffers_and_is_drawn_no_more() {
    let ctx = context();
    let mut renderer =
        Renderer::new(std::sync::Arc::clone(&ctx.gl), ShaderLibrary::embedded()).expect("starts");
    let kept = renderer
        .add_mesh(&shapes::sphere(1.0, 16, 8))
        .expect("mesh");
    let temporary = renderer.add_mesh(&shapes::sphere(0.5, 8, 4)).expect("mesh");
    let f = frame(&[kept, temporary], None, None, RenderConfig::default());
    draw(&mut renderer, &f);
    assert_eq!(renderer.stats().draw_calls, 2);
    let buffers = live(&ctx.gl).buffers;

    assert!(renderer.remove_mesh(temporary));
    assert_eq!(
        live(&ctx.gl).buffers,
        buffers - 2,
        "vertex and index buffers"
    );
    assert_eq!(renderer.mesh_counts(temporary), None);
    assert!(renderer.mesh_counts(kept).is_some());
    draw(&mut renderer, &f);
    assert_eq!(renderer.stats().draw_calls, 1);
    assert!(!renderer.remove_mesh(temporary), "already gone");
    // A handle is not given out twice: the stale one stays empty.
    let next = renderer.add_mesh(&shapes::sphere(0.5, 8, 4)).expect("mesh");
    assert_ne!(next, temporary);
    assert_eq!(renderer.mesh_counts(temporary), None);
}

/// How many live textures have `min` as their minification filter.
fn textures_filtered(gl: &glow::Context, min: u32) -> usize {
    (1..NAMES)
        .filter_map(std::num::NonZeroU32::new)
        .map(glow::NativeTexture)
        // SAFETY: queries of live textures of this context, bound to query them.
        .filter(|&t| unsafe {
            gl.is_texture(t) && {
                gl.bind_texture(glow::TEXTURE_2D, Some(t));
                gl.get_tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER) == min as i32
            }
        })
        .count()
}

#[test]
fn the_frame_s_texture_filter_reaches_the_textures_but_not_the_heightmap() {
    let ctx = context();
    let gl = &ctx.gl;
    let mut renderer =
        Renderer::new(std::sync::Arc::clone(gl), ShaderLibrary::embedded()).expect("starts");
    let sphere = renderer
        .add_mesh(&shapes::sphere(1.0, 16, 8))
        .expect("mesh");
    let colour = renderer.add_texture(&checker()).expect("texture");
    let heightmap = renderer.add_heightmap(&checker()).expect("heightmap");
    let linear = textures_filtered(gl, glow::LINEAR);
    for (filter, min) in [
        (TextureFilter::Nearest, glow::NEAREST),
        (TextureFilter::Mipmapped, glow::LINEAR_MIPMAP_LINEAR),
    ] {
        let config = RenderConfig {
            texture_filter: filter,
            ..RenderConfig::default()
        };
        draw(
            &mut renderer,
            &frame(&[sphere], Some(colour), Some(heightmap), config),
        );
        assert_eq!(renderer.texture_filter(), filter);
        assert_eq!(
            textures_filtered(gl, min),
            1,
            "{filter:?}: the colour texture"
        );
        assert_eq!(
            textures_filtered(gl, glow::LINEAR),
            linear - 1,
            "{filter:?}: the heightmap and the fallbacks stay bilinear"
        );
    }
    // A texture added now takes the last frame's filter.
    renderer.add_texture(&checker()).expect("texture");
    assert_eq!(textures_filtered(gl, glow::LINEAR_MIPMAP_LINEAR), 2);
}

/// Draws one untextured, emissive mesh with `model` and the camera at
/// `distance`; returns the picture and the draws whose back faces were
/// culled.
fn draw_solid(
    renderer: &mut Renderer,
    mesh: Mesh,
    model: Mat4,
    distance: f32,
    config: RenderConfig,
    wireframe: bool,
) -> (Vec<u8>, u32) {
    let mut f = frame(&[mesh], None, None, config);
    let camera = Camera {
        distance,
        ..Camera::default()
    };
    f.view = camera.view();
    f.projection = camera.projection(Projection::Perspective, SIZE, SIZE);
    f.lines.clear();
    f.light_markers.clear();
    f.config.wireframe = wireframe;
    f.materials[0].emission = [0.5, 0.5, 0.5, 1.0];
    f.draws[0].model = model;
    f.draws[0].normal_matrix = Mat3::from_mat4(f.view * model).inverse().transpose();
    f.draws[0].mirrored = Mat3::from_mat4(model).determinant() < 0.0;
    let gl = std::sync::Arc::clone(renderer.gl());
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(SIZE, SIZE)).expect("target");
    renderer.render(&f, Target::Offscreen(&target));
    assert_eq!(renderer.last_error(), None);
    let pixels = target.read_rgba8(&gl);
    target.delete(&gl);
    (pixels, renderer.stats().culled_draws)
}

/// A sphere of radius 1.5, and the same triangles with one drawn twice:
/// no longer a closed surface, so drawn whole where the sphere is culled.
fn solid_and_open_twin(renderer: &mut Renderer) -> (Mesh, Mesh) {
    let solid = shapes::sphere(1.5, 24, 12);
    let mut open = solid.clone();
    let first: Vec<u32> = open.indices[..3].to_vec();
    open.indices.extend(first);
    (
        renderer.add_mesh(&solid).expect("mesh"),
        renderer.add_mesh(&open).expect("mesh"),
    )
}

/// Pixels drawn by an emissive mesh over the black clear colour.
fn drawn(pixels: &[u8]) -> usize {
    pixels.chunks_exact(4).filter(|p| p[0] >= 120).count()
}

#[test]
fn a_solid_seen_from_outside_culls_its_back_faces_and_draws_the_same_picture() {
    let ctx = context();
    let mut renderer =
        Renderer::new(std::sync::Arc::clone(&ctx.gl), ShaderLibrary::embedded()).expect("starts");
    // The open twin is never culled; its doubled triangle fails the
    // depth test.
    let (solid, open) = solid_and_open_twin(&mut renderer);
    for msaa_samples in [1, 4] {
        let config = RenderConfig {
            msaa_samples,
            ..RenderConfig::default()
        };
        let (culled_picture, culled) =
            draw_solid(&mut renderer, solid, Mat4::IDENTITY, 8.0, config, false);
        let (picture, none) = draw_solid(&mut renderer, open, Mat4::IDENTITY, 8.0, config, false);
        assert_eq!((culled, none), (1, 0), "{msaa_samples}×");
        assert!(drawn(&picture) > 400, "{} pixels", drawn(&picture));
        let differ = culled_picture
            .iter()
            .zip(&picture)
            .filter(|(a, b)| a.abs_diff(**b) > 1)
            .count();
        assert_eq!(differ, 0, "{msaa_samples}×: culling changed the picture");
    }
    // Mirrored, its front faces wind the other way: still culled, still
    // the same sphere.
    let (plain, _) = draw_solid(
        &mut renderer,
        solid,
        Mat4::IDENTITY,
        8.0,
        RenderConfig::default(),
        false,
    );
    let mirror = Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0));
    let (mirrored, culled) = draw_solid(
        &mut renderer,
        solid,
        mirror,
        8.0,
        RenderConfig::default(),
        false,
    );
    assert_eq!(culled, 1);
    assert!(drawn(&mirrored).abs_diff(drawn(&plain)) <= drawn(&plain) / 100);
    // In wireframe the back edges show: nothing is culled.
    let (_, culled) = draw_solid(
        &mut renderer,
        solid,
        Mat4::IDENTITY,
        8.0,
        RenderConfig::default(),
        true,
    );
    assert_eq!(culled, 0, "wireframe");
}

#[test]
fn a_discarding_solid_s_depth_pass_takes_front_faces_first_and_draws_the_same_picture() {
    let ctx = context();
    let mut renderer =
        Renderer::new(std::sync::Arc::clone(&ctx.gl), ShaderLibrary::embedded()).expect("starts");
    let texture = renderer.add_texture(&checker()).expect("texture");
    // The open twin's depth pass is one draw of every face.
    let (solid, open) = solid_and_open_twin(&mut renderer);
    for model in [Mat4::IDENTITY, Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0))] {
        let mut draw_one = |mesh: Mesh, discard: bool| {
            let mut f = frame(&[mesh], Some(texture), None, RenderConfig::default());
            f.lines.clear();
            f.light_markers.clear();
            f.vars[0].switches.discard_dark = discard;
            f.draws[0].model = model;
            f.draws[0].normal_matrix = Mat3::from_mat4(f.view * model).inverse().transpose();
            f.draws[0].mirrored = model.determinant() < 0.0;
            let px = picture(&mut renderer, &f);
            (px, renderer.stats().draw_calls)
        };
        let (split, split_draws) = draw_one(solid, true);
        let (whole, whole_draws) = draw_one(open, true);
        let (kept, _) = draw_one(solid, false);
        // Depth pass: front faces, then back faces; then the shading pass.
        assert_eq!((split_draws, whole_draws), (3, 2));
        let differ = |a: &[u8], b: &[u8]| a.iter().zip(b).filter(|(x, y)| x != y).count();
        assert_eq!(
            differ(&split, &whole),
            0,
            "the split depth pass changed the picture"
        );
        // The checker's dark squares are holes: the picture is not the
        // sphere drawn without them.
        assert!(differ(&split, &kept) > 200, "no holes");
        assert!(drawn(&split) > 100);
    }
}

#[test]
fn a_solid_the_eye_is_in_or_the_near_plane_cuts_shows_its_inside() {
    let ctx = context();
    let mut renderer =
        Renderer::new(std::sync::Arc::clone(&ctx.gl), ShaderLibrary::embedded()).expect("starts");
    let sphere = renderer
        .add_mesh(&shapes::sphere(1.0, 24, 12))
        .expect("mesh");
    let all = (SIZE * SIZE) as usize;
    // The eye at 8 inside a sphere of radius 20: every pixel is its inside.
    let big = Mat4::from_scale(Vec3::splat(20.0));
    let (inside, culled) = draw_solid(
        &mut renderer,
        sphere,
        big,
        8.0,
        RenderConfig::default(),
        false,
    );
    assert_eq!((culled, drawn(&inside)), (0, all));
    // The eye 0.05 outside a sphere of radius 7.95, nearer than the near
    // plane (0.1): the plane cuts a hole through which the inside shows,
    // so the centre of the picture is drawn.
    let cut = Mat4::from_scale(Vec3::splat(7.95));
    let (open, culled) = draw_solid(
        &mut renderer,
        sphere,
        cut,
        8.0,
        RenderConfig::default(),
        false,
    );
    assert_eq!(culled, 0);
    let centre = ((SIZE / 2 * SIZE + SIZE / 2) * 4) as usize;
    assert!(
        open[centre] >= 120,
        "the hole shows nothing: {:?}",
        &open[centre..centre + 4]
    );
    // Well outside, it is culled.
    let (_, culled) = draw_solid(
        &mut renderer,
        sphere,
        Mat4::IDENTITY,
        8.0,
        RenderConfig::default(),
        false,
    );
    assert_eq!(culled, 1);
    // Unless its dark texels are discarded: the holes show its inside.
    let texture = renderer.add_texture(&checker()).expect("texture");
    draw(
        &mut renderer,
        &frame(&[sphere], Some(texture), None, RenderConfig::default()),
    );
    assert_eq!(
        renderer.stats().culled_draws,
        0,
        "a textured mesh with holes"
    );
}

#[test]
fn unchanged_blocks_are_not_written_again_and_every_change_reaches_the_picture() {
    let ctx = context();
    let start = || {
        let mut r = Renderer::new(std::sync::Arc::clone(&ctx.gl), ShaderLibrary::embedded())
            .expect("starts");
        let sphere = r.add_mesh(&shapes::sphere(1.0, 16, 8)).expect("mesh");
        (r, sphere)
    };
    let (mut a, sphere) = start();
    let mut f = frame(&[sphere], None, None, RenderConfig::default());
    let first = picture(&mut a, &f);
    assert_eq!(
        a.stats().uniform_writes,
        3,
        "a first frame writes every buffer"
    );
    let again = picture(&mut a, &f);
    assert_eq!((a.stats().uniform_writes, a.stats().uniform_bytes), (0, 0));
    assert_eq!(again, first);

    // A material rewrites the draws' buffer, a light the lights' buffer.
    f.materials[0].diffuse = [1.0, 0.2, 0.1, 1.0];
    let tinted = picture(&mut a, &f);
    assert_eq!(a.stats().uniform_writes, 1);
    assert_ne!(tinted, first, "the new material is drawn");
    f.light_source.diffuse[0] = [0.3, 1.0, 0.3, 1.0];
    let relit = picture(&mut a, &f);
    assert_eq!(a.stats().uniform_writes, 1);
    assert_ne!(relit, tinted, "the new light is drawn");

    // A second renderer on the same context binds its own buffers; the
    // first binds its own again on its next frame.
    let (mut b, sphere_b) = start();
    let mut g = frame(&[sphere_b], None, None, RenderConfig::default());
    assert_eq!(picture(&mut b, &g), first);
    assert_eq!(picture(&mut a, &f), relit);
    assert_eq!(a.stats().uniform_writes, 0);
    // And what the first drew after its changes is what a renderer
    // that never saw the old blocks draws.
    g.materials[0] = f.materials[0];
    g.light_source = f.light_source;
    assert_eq!(picture(&mut b, &g), relit);
}
