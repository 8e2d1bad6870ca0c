//! `Scene`: the core's synthetic webcam [`Scene`], rendered into JavaScript
//! arrays (a tracker's `frameBuffer()` view among them).

use finger_mouse::error::f64_text;
use finger_mouse_scenes::{SCENE_NAMES, Scene, frame_stamp};
use finger_mouse_wasm_convert::convert::{
    JsResult, MAX_SAFE_INTEGER, boolean, core_err, frame_size, rect_object, seed, set, string,
    whole,
};
use finger_mouse_wasm_convert::rgba::Rgba;
use js_sys::{Object, Uint8ClampedArray};
use wasm_bindgen::prelude::*;

/// A synthetic webcam scene with exact ground truth (the core [`Scene`]):
/// the same scenes the Rust tests use.
///
/// JavaScript: `new Scene(name, seed, width?, height?)`.
#[wasm_bindgen(js_name = Scene)]
pub struct JsScene {
    scene: Scene,
    scratch: Vec<u8>,
}

#[wasm_bindgen(js_class = Scene)]
impl JsScene {
    /// The scene `name` (see `Scene.names()`) drawn with noise seed `seed`,
    /// at its own size or at `width × height`.
    ///
    /// # Errors
    ///
    /// Throws when `name` is not a scene's name, `seed` not a seed, or the
    /// size not a frame size.
    #[wasm_bindgen(constructor)]
    pub fn new(
        name: &JsValue,
        seed: &JsValue,
        width: &JsValue,
        height: &JsValue,
    ) -> JsResult<JsScene> {
        let names = SCENE_NAMES.join(", ");
        let name = string("name", name, &format!("one of {names}"))?;
        let seed = if seed.is_undefined() {
            1
        } else {
            self::seed(seed)?
        };
        let scene = if width.is_undefined() && height.is_undefined() {
            Scene::named(&name, seed)
        } else {
            let (w, h) = frame_size(width, height)?;
            Scene::named_with_size(&name, seed, w, h)
        }
        .map_err(core_err)?;
        Ok(JsScene {
            scene,
            scratch: Vec::new(),
        })
    }

    /// The names of the scenes.
    pub fn names() -> Vec<String> {
        SCENE_NAMES.iter().map(|s| s.to_string()).collect()
    }

    /// Number of frames.
    #[wasm_bindgen(getter)]
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.scene.len()
    }

    /// Frame width in pixels.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.scene.width()
    }

    /// Frame height in pixels.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.scene.height()
    }

    /// Frames per second the scene is meant to be played at.
    #[wasm_bindgen(getter)]
    pub fn fps(&self) -> f64 {
        self.scene.fps() as f64
    }

    /// The true fingertip position in frame `i`, `{x, y}`, or `null` when the
    /// tip is not in view.
    ///
    /// # Errors
    ///
    /// Throws when `i` is not a frame index of the scene.
    pub fn truth(&self, i: &JsValue) -> JsResult<JsValue> {
        let i = self.index(i)?;
        Ok(match self.scene.truth(i) {
            Some((x, y)) => {
                let o = Object::new();
                set(&o, &"x".into(), x.into());
                set(&o, &"y".into(), y.into());
                o.into()
            }
            None => JsValue::NULL,
        })
    }

    /// The box to start a tracker with, `{x, y, width, height}`.
    #[wasm_bindgen(js_name = initialBox)]
    pub fn initial_box(&self) -> Object {
        rect_object(self.scene.initial_box())
    }

    /// Renders frame `i` into `rgba` (`Uint8Array` or `Uint8ClampedArray` of
    /// `width × height × 4` bytes), such as a tracker's `frameBuffer()`
    /// (a view of the main module's memory: one copy, as this module has its
    /// own memory). With `stamp` true, the frame's index is written into its
    /// top-left corner ([`frame_stamp`]), so that a test can tell which
    /// frame a tip came from after the picture went through a stream.
    ///
    /// # Errors
    ///
    /// Throws when `i` is not a frame index, `rgba` not a frame of the
    /// scene's size, or `stamp` given and not `true` or `false`.
    #[wasm_bindgen(js_name = renderInto)]
    pub fn render_into(&mut self, i: &JsValue, rgba: &JsValue, stamp: &JsValue) -> JsResult<()> {
        let i = self.index(i)?;
        let stamp = !stamp.is_undefined() && boolean("stamp", stamp)?;
        // `rgba` may be a view of wasm memory, detached if the scratch
        // buffer's allocation grows the memory: made again before writing.
        let rgba = Rgba::new(rgba, self.scene.width(), self.scene.height())?;
        self.render_scratch(i)?;
        if stamp {
            let (w, h) = (self.scene.width(), self.scene.height());
            frame_stamp::stamp_mut(&mut self.scratch, w, h, i as u32);
        }
        rgba.view()?.copy_from(&self.scratch);
        Ok(())
    }

    /// Renders frame `i` into a new `Uint8ClampedArray` (for `ImageData`).
    ///
    /// # Errors
    ///
    /// Throws when `i` is not a frame index.
    pub fn render(&mut self, i: &JsValue) -> JsResult<Uint8ClampedArray> {
        let i = self.index(i)?;
        self.render_scratch(i)?;
        Ok(Uint8ClampedArray::from(&self.scratch[..]))
    }
}

impl JsScene {
    /// The frame index `i`, checked to be one of the scene's.
    fn index(&self, i: &JsValue) -> JsResult<usize> {
        let n = self.scene.len();
        let expected = format!("a frame index from 0 to {}", n.saturating_sub(1));
        let i = whole("frame", i, 0.0, MAX_SAFE_INTEGER, &expected)?;
        if (i as usize) < n {
            Ok(i as usize)
        } else {
            Err(JsError::new(&format!(
                "frame = {} is not allowed: it must be {expected}",
                f64_text(i)
            )))
        }
    }

    /// Renders frame `i` into the scratch buffer (`width × height × 4`
    /// bytes).
    fn render_scratch(&mut self, i: usize) -> JsResult<()> {
        let len = self.scene.width() as usize * self.scene.height() as usize * 4;
        self.scratch.resize(len, 0);
        self.scene
            .render_mut(i, &mut self.scratch)
            .map_err(core_err)
    }
}
