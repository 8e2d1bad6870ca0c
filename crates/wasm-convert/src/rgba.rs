//! RGBA frame arguments: a `Uint8Array` or `Uint8ClampedArray` checked to
//! hold one frame, and [`Rgba`], which still reads one after wasm memory
//! grows.
//!
//! A frame argument is read through the typed arrays' own getters
//! (`%TypedArray%.prototype`'s `buffer`, `byteOffset`, `byteLength` and
//! `@@toStringTag`), taken once, never through the argument's properties: a
//! Proxy of a `Uint8Array` passes `instanceof` and then throws from every
//! property read, and an array can be given properties of its own that lie
//! or throw. An exception thrown there passed through wasm, which leaves the
//! Rust frames it crossed unfinished (after some two hundred, the module
//! trapped: "table index is out of bounds"); a lie could point a frame's
//! view anywhere in a module's memory (issue 28, found by
//! scripts/fuzz-wasm.mjs). The getters read the array's internal slots, so
//! neither can happen: anything but a genuine typed array is refused.

use crate::convert::{JsResult, describe};
use js_sys::{Function, Reflect, Symbol, Uint8Array};
use wasm_bindgen::prelude::*;

/// The getters of `%TypedArray%.prototype` that a frame argument is read
/// through.
struct Intrinsics {
    /// `@@toStringTag`: the array's type name, `undefined` for anything
    /// that is not a typed array (a Proxy included); never throws.
    tag: Function,
    buffer: Function,
    byte_offset: Function,
    byte_length: Function,
}

thread_local! {
    /// Taken once, from the module's own first typed array.
    static INTRINSICS: Option<Intrinsics> = Intrinsics::new();
}

impl Intrinsics {
    fn new() -> Option<Intrinsics> {
        let own: JsValue = Uint8Array::new_with_length(0).into();
        let proto: JsValue = Reflect::get_prototype_of(&own).ok()?.into();
        let typed = Reflect::get_prototype_of(&proto).ok()?;
        let getter = |key: JsValue| -> Option<Function> {
            let d = Reflect::get_own_property_descriptor(&typed, &key).ok()?;
            Reflect::get(&d, &JsValue::from_str("get"))
                .ok()?
                .dyn_into::<Function>()
                .ok()
        };
        Some(Intrinsics {
            tag: getter(Symbol::to_string_tag().into())?,
            buffer: getter("buffer".into())?,
            byte_offset: getter("byteOffset".into())?,
            byte_length: getter("byteLength".into())?,
        })
    }

    /// The bytes of `v` as a `Uint8Array` of the module's own making, when
    /// `v` is a `Uint8Array` or a `Uint8ClampedArray`.
    fn bytes(&self, v: &JsValue) -> Option<Uint8Array> {
        let tag = self.tag.call0(v).ok()?.as_string()?;
        if tag != "Uint8Array" && tag != "Uint8ClampedArray" {
            return None;
        }
        let read = |f: &Function| f.call0(v).ok();
        let length = read(&self.byte_length)?.as_f64()?;
        if length == 0.0 {
            // Detached, or of no pixels: a view of a detached buffer cannot
            // be made.
            return Some(Uint8Array::new_with_length(0));
        }
        let offset = read(&self.byte_offset)?.as_f64()?;
        let buffer = read(&self.buffer)?;
        Some(Uint8Array::new_with_byte_offset_and_length(
            &buffer,
            offset as u32,
            length as u32,
        ))
    }
}

/// An RGBA buffer argument: a `Uint8Array` or `Uint8ClampedArray` of exactly
/// `expected` bytes. Returns the bytes as a `Uint8Array` of the module's own
/// making over the same memory (one small JS object), read through the
/// typed arrays' own getters (see the module docs).
///
/// # Errors
///
/// Throws when `v` is not such an array, or has another length.
pub fn rgba_array(
    name: &str,
    v: &JsValue,
    expected: usize,
    width: u32,
    height: u32,
) -> JsResult<Uint8Array> {
    let array = INTRINSICS.with(|i| i.as_ref().and_then(|i| i.bytes(v)));
    let Some(array) = array else {
        return Err(JsError::new(&format!(
            "{name} must be a Uint8Array or Uint8ClampedArray of RGBA pixels (such as \
             ImageData.data), not {}",
            describe(v)
        )));
    };
    if array.length() as usize != expected {
        return Err(JsError::new(&format!(
            "{name} has {} bytes but a {width}×{height} frame needs {expected} \
             (width × height × 4 bytes of RGBA)",
            array.length()
        )));
    }
    Ok(array)
}

/// The buffer of the module's memory (replaced when the memory grows).
fn memory_buffer() -> JsValue {
    wasm_bindgen::memory()
        .unchecked_into::<js_sys::WebAssembly::Memory>()
        .buffer()
}

/// A checked RGBA argument that is still readable (and writable) after wasm
/// memory grows, as any allocation may make it do: when the array is a view
/// of wasm memory (such as another object's `frameBuffer()`), growing
/// detaches it, so it is remembered by its offset and made again on use.
pub struct Rgba {
    array: Uint8Array,
    /// The byte offset in wasm memory, when `array` is a view of it.
    in_wasm: Option<u32>,
    /// The checked length, `width × height × 4` bytes.
    len: usize,
}

impl Rgba {
    /// The frame argument `v` (named `rgba` in messages), checked to hold a
    /// `width × height` frame.
    ///
    /// # Errors
    ///
    /// Throws as [`rgba_array`] does.
    pub fn new(v: &JsValue, width: u32, height: u32) -> JsResult<Rgba> {
        let len = width as usize * height as usize * 4;
        let array = rgba_array("rgba", v, len, width, height)?;
        let in_wasm =
            (JsValue::from(array.buffer()) == memory_buffer()).then(|| array.byte_offset());
        Ok(Rgba {
            array,
            in_wasm,
            len,
        })
    }

    /// The array, made again over the current memory if it is a view of
    /// wasm memory; checked to still have the checked length.
    ///
    /// # Errors
    ///
    /// Throws when the array's buffer was detached or resized since it was checked.
    pub fn view(&self) -> JsResult<Uint8Array> {
        let len = self.len;
        let view = match self.in_wasm {
            Some(offset) => {
                Uint8Array::new_with_byte_offset_and_length(&memory_buffer(), offset, len as u32)
            }
            None => self.array.clone(),
        };
        if view.length() as usize == len {
            Ok(view)
        } else {
            // Only JavaScript can detach or shrink a buffer, and none runs
            // here; checked anyway, since copying would panic.
            Err(JsError::new(&format!(
                "rgba now has {} bytes instead of {len}: its ArrayBuffer was detached or \
                 resized while it was being read; pass the frame again",
                view.length()
            )))
        }
    }

    /// The bytes, copied into a new buffer. The allocation may grow wasm
    /// memory, which is why the view is made after it.
    ///
    /// # Errors
    ///
    /// Throws as [`Rgba::view`] does.
    pub fn to_vec(&self) -> JsResult<Vec<u8>> {
        let mut buffer = vec![0u8; self.len];
        self.view()?.copy_to(&mut buffer);
        Ok(buffer)
    }
}
