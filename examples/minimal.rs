//! The smallest program that draws with lueur's engine directly: a world
//! holding a sphere with a material and one light, the systems stepped
//! once, the frame extracted and rendered headless into a PNG. No viewer,
//! no command line, no `App`: the engine's own API, to copy when starting
//! a program of your own.
//!
//! ```sh
//! cargo run --example minimal -- minimal.png
//! ```
//!
//! It needs OpenGL 4.1 core or newer, from a GPU or, without one, Mesa's
//! llvmpipe.

use std::sync::Arc;

use anyhow::Context as _;
use glam::{UVec2, Vec4};
use hecs::World;
use lueur_core::extract::extract_frame;
use lueur_core::{
    FrameData, Light, Material, Mesh, RenderChoices, RenderConfig, Resources, Transform, systems,
};
use lueur_gl::{
    DevicePreference, Offscreen, OffscreenSpec, Renderer, ShaderLibrary, Target, create_headless,
};

/// Size of the picture, in pixels.
pub const WIDTH: u32 = 400;
/// Height of the picture, in pixels.
pub const HEIGHT: u32 = 300;
/// Radius of the sphere, centred on the origin the camera looks at.
pub const RADIUS: f32 = 4.0;

/// Puts the scene in the world: the sphere, with an orange material, and
/// a white light above, to the right of and in front of the camera.
pub fn spawn_scene(world: &mut World, sphere: Mesh) {
    let orange = Material {
        diffuse: Vec4::new(0.9, 0.5, 0.2, 1.0),
        specular: Vec4::splat(0.6),
        shininess: 40.0,
        ..Material::default()
    };
    world.spawn((sphere, Transform::from_scale(RADIUS), orange));
    world.spawn((Light {
        ambient: Vec4::new(0.1, 0.1, 0.1, 1.0),
        diffuse: Vec4::ONE,
        specular: Vec4::ONE,
        position: Vec4::new(20.0, 15.0, 10.0, 1.0),
        constant_attenuation: 1.0,
        linear_attenuation: 0.0,
        quadratic_attenuation: 0.0,
    },));
}

/// Builds the scene, steps the systems once, and renders it into an
/// offscreen target; returns the frame drawn and its RGBA8 pixels, top
/// row first.
pub fn render(width: u32, height: u32) -> anyhow::Result<(FrameData, Vec<u8>)> {
    // The context first: everything GL below is dropped before it.
    let ctx = create_headless(DevicePreference::Hardware)
        .context("an OpenGL 4.1 (or newer) core context")?;
    let mut renderer = Renderer::new(Arc::clone(&ctx.gl), ShaderLibrary::embedded())?;
    let sphere = lueur_mesh::sphere(1.0, 64, 32);
    let sphere = renderer.add_mesh(&sphere).map_err(anyhow::Error::msg)?;

    let mut world = World::new();
    spawn_scene(&mut world, sphere);
    let mut res = Resources::default();
    res.settings.show_axes = false;
    // Nothing asks to quit or to reload here, so the requests are empty.
    let _requests = systems::update(&mut world, &mut res, 1.0 / 60.0);

    let mut frame = FrameData::default();
    let viewport = UVec2::new(width, height);
    extract_frame(
        &world,
        &res.settings,
        &res.camera,
        &res.light_model,
        viewport,
        RenderConfig::new(&res.settings, RenderChoices::default()),
        &mut frame,
    );

    let target =
        Offscreen::new(&ctx.gl, OffscreenSpec::rgba8(width, height)).map_err(anyhow::Error::msg)?;
    renderer.render(&frame, Target::Offscreen(&target));
    let pixels = target.read_rgba8(&ctx.gl);
    target.delete(&ctx.gl);
    if let Some(e) = renderer.last_error() {
        anyhow::bail!("the renderer: {e}");
    }
    Ok((frame, pixels))
}

fn main() -> anyhow::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "minimal.png".into());
    let (_, pixels) = render(WIDTH, HEIGHT)?;
    image::save_buffer(&out, &pixels, WIDTH, HEIGHT, image::ColorType::Rgba8)
        .with_context(|| format!("cannot write {out}"))?;
    println!("wrote {out}");
    Ok(())
}
