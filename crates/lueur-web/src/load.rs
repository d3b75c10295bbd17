//! The app in a browser, which has no file system: the TP's textures, a
//! scene file and everything it names come from the page's server (or
//! from the files the user picked), held in memory by `lueur::files`.
//!
//! Which files a scene needs is only known by loading it (an OBJ names
//! its MTL, the MTL its textures), so the app is built, the files it
//! asked for and memory lacked are fetched, and it is built again, until
//! a build asks for nothing new. A file the server does not have is
//! recorded as missing, so the last build reports it exactly as the
//! native viewer reports a missing file. Files already fetched are kept
//! for the next scene.
//!
//! What goes wrong is said in the page's terms: a scene from the address
//! is named by its query parameter and value (scene=`x.ron`), and a
//! scene file the server did not give is refused with the fetch's reason
//! (the URL fetched and its HTTP status), before anything is built.

use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;

use lueur::app::{App, AppOptions, SceneSource};
use lueur::files::Files;
use lueur_core::ShaderMode;

use crate::fetch;
use crate::query::SceneUrl;

/// Where the picked files live, beside nothing on the server.
pub const PICKED: &str = "picked";

/// The asset folder, relative to the page.
pub const ASSETS: &str = "assets";

/// Builds at most this many times: a scene, its OBJ, its MTL and the
/// MTL's textures are four rounds.
const MAX_ROUNDS: usize = 6;

/// Every file fetched or picked so far: bytes, or `None` where the server
/// had none, and then why.
#[derive(Debug, Default)]
pub struct FileCache {
    files: HashMap<PathBuf, Option<Arc<[u8]>>>,
    failed: HashMap<PathBuf, String>,
}

impl FileCache {
    /// Adds files the user picked, under [`PICKED`]; returns their paths.
    pub fn add_picked(&mut self, picked: Vec<(String, Vec<u8>)>) -> Vec<PathBuf> {
        picked
            .into_iter()
            .map(|(name, bytes)| {
                let path = Path::new(PICKED).join(name);
                self.files.insert(path.clone(), Some(Arc::from(bytes)));
                path
            })
            .collect()
    }

    fn files(&self) -> Files {
        // The page's build always holds its asset folder (web/build.sh),
        // however few of its files were fetched.
        Files::in_memory_with_folders(
            self.files.iter().map(|(p, b)| (p.clone(), b.clone())),
            [PathBuf::from(ASSETS)],
        )
    }

    /// Fetches `paths` from the server (those under [`PICKED`] are only
    /// the user's: they are missing if not picked).
    async fn fetch(cache: &RefCell<Self>, paths: Vec<PathBuf>) {
        let (picked, remote): (Vec<PathBuf>, Vec<PathBuf>) =
            paths.into_iter().partition(|p| p.starts_with(PICKED));
        let urls: Vec<String> = remote.iter().map(|p| p.display().to_string()).collect();
        let fetched = fetch::all(&urls, false).await;
        let mut c = cache.borrow_mut();
        for p in picked {
            c.files.insert(p, None);
        }
        for (p, r) in remote.into_iter().zip(fetched) {
            match r {
                Ok(bytes) => {
                    c.failed.remove(&p);
                    c.files.insert(p, Some(Arc::from(bytes)));
                }
                Err(e) => {
                    log::info!("{e}");
                    c.failed.insert(p.clone(), e);
                    c.files.insert(p, None);
                }
            }
        }
    }
}

/// What to show.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// The TP scene.
    Tp,
    /// A scene or a model from the page's address.
    Url(SceneUrl),
    /// A scene file (`.ron`) or a model the user picked.
    Picked(PathBuf),
}

impl Source {
    fn scene(&self) -> Option<SceneSource> {
        match self {
            Source::Tp => None,
            Source::Url(SceneUrl::Scene(url)) => Some(SceneSource::File(url.into())),
            Source::Url(SceneUrl::Obj(url)) => Some(SceneSource::Obj(url.into())),
            Source::Picked(path) => Some(
                if path
                    .extension()
                    .is_some_and(|e| e.eq_ignore_ascii_case("ron"))
                {
                    SceneSource::File(path.clone())
                } else {
                    SceneSource::Obj(path.clone())
                },
            ),
        }
    }

    /// How the page's messages name the source: the query parameter and
    /// its value (a picked file's messages name it already).
    fn name(&self) -> Option<String> {
        match self {
            Source::Url(SceneUrl::Scene(url)) => Some(format!("scene=`{url}`")),
            Source::Url(SceneUrl::Obj(url)) => Some(format!("obj=`{url}`")),
            Source::Tp | Source::Picked(_) => None,
        }
    }

    /// `message` about this source, said with its [`Self::name`] (and
    /// without the value again where the message begins with it).
    fn say(&self, message: &str) -> String {
        let (Some(name), Source::Url(SceneUrl::Scene(url) | SceneUrl::Obj(url))) =
            (self.name(), self)
        else {
            return message.to_string();
        };
        let reason = message
            .strip_prefix(url.as_str())
            .and_then(|m| m.strip_prefix(": "))
            .unwrap_or(message);
        format!("{name}: {reason}")
    }

    /// The files to fetch before the first build.
    fn first_files(&self) -> Vec<PathBuf> {
        match self {
            Source::Tp => lueur::assets::tp_files()
                .into_iter()
                .map(|f| Path::new(ASSETS).join(f))
                .collect(),
            Source::Url(SceneUrl::Scene(url) | SceneUrl::Obj(url)) => vec![url.into()],
            Source::Picked(_) => Vec::new(),
        }
    }
}

/// Builds the app for `source` on `gl`, fetching what it needs. A scene
/// that fails leaves the TP scene in its place, with the error among its
/// messages; only a TP scene that cannot start (a shader that does not
/// compile) is an error. Beside the app comes what the page's error box
/// shows: the scene's error, or what loading a scene left out or replaced
/// (the messages of its load), each in the page's terms.
pub async fn load(
    gl: Arc<glow::Context>,
    cache: Rc<RefCell<FileCache>>,
    source: Source,
    shader_mode: Option<ShaderMode>,
) -> Result<(App, Option<String>), String> {
    let build = |files: Files, source: &Source| {
        let options = AppOptions {
            assets_dir: PathBuf::from(ASSETS),
            shader_dir: None,
            scene: source.scene(),
            shader_mode,
            files,
            ..AppOptions::default()
        };
        App::new(Arc::clone(&gl), &options)
    };
    let mut wanted = source.first_files();
    let mut built = None;
    for round in 0..MAX_ROUNDS {
        let missing: Vec<PathBuf> = {
            let c = cache.borrow();
            wanted
                .iter()
                .filter(|p| !c.files.contains_key(*p))
                .cloned()
                .collect()
        };
        FileCache::fetch(&cache, missing).await;
        if round == 0 && matches!(source, Source::Url(_)) {
            // The server did not give the scene's own file: its reason is
            // the scene's error, rather than a file the build cannot read.
            let failed = wanted
                .iter()
                .find_map(|p| cache.borrow().failed.get(p).cloned());
            if let Some(e) = failed {
                built = Some(Err(e));
                break;
            }
        }
        let files = cache.borrow().files();
        let app = build(files.clone(), &source).map_err(|e| e.to_string());
        // Memory answered every read: nothing new to fetch.
        wanted = files.wanted();
        built = Some(app);
        if wanted.is_empty() {
            break;
        }
    }
    match built.unwrap_or_else(|| Err("nothing to build".into())) {
        Ok(mut app) if source != Source::Tp => {
            app.messages = app.messages.iter().map(|m| source.say(m)).collect();
            let notice = (!app.messages.is_empty()).then(|| app.messages.join("\n"));
            Ok((app, notice))
        }
        Ok(app) => Ok((app, None)),
        Err(e) if source != Source::Tp => {
            let (mut app, _) = Box::pin(load(gl, cache, Source::Tp, shader_mode)).await?;
            let e = format!("{}; showing the TP scene", source.say(&e));
            app.messages.push(e.clone());
            Ok((app, Some(e)))
        }
        Err(e) => Err(e),
    }
}
