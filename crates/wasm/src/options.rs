//! Options objects (`{ particles: 300, dwell: { timeMs: 800 } }`) read into
//! the core's configs, and read back out of them.
//!
//! Each config has one table, [`Options`], that names each JavaScript key
//! once, with the field it sets and what it takes: the same table checks an
//! object for unknown keys (`partciles` throws, "did you mean 'particles'?",
//! naming the known keys in the table's order), reads the keys present over
//! a config, and, for the pointer's settings, writes a config back as an
//! object with the keys in that order.
//!
//! What is generic over the config is kept to the match in
//! [`Key::read_into`] and the loop of [`Options::object`]: the lookups, the
//! checks of keys and their messages exist once, over [`Names`]. That is
//! what makes the tables smaller in the module than the two-way mapping by
//! hand that they replaced.

use crate::convert::{
    JsResult, boolean, describe, get, is_object, not_allowed, number, own_keys, set, whole,
};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// The options of one config `C`: its keys, in the order in which they are
/// read, listed in messages and written back.
pub(crate) struct Options<C: 'static>(pub(crate) &'static [Key<C>]);

/// One key of an options object: its JavaScript name and what it takes.
pub(crate) struct Key<C> {
    name: &'static str,
    value: Value<C>,
}

/// What a key takes, and the field of the config `C` it sets.
enum Value<C> {
    /// A number, stored as `f32`.
    F32(fn(&mut C) -> &mut f32, &'static Takes),
    /// A number, stored as `f64`.
    F64(fn(&mut C) -> &mut f64, &'static Takes),
    /// A whole number from 0 to the `Takes`'s `max`.
    U32(fn(&mut C) -> &mut u32, &'static Takes),
    /// `true` or `false`.
    Bool(fn(&mut C) -> &mut bool),
    /// Anything else: read by the function (given the name to use in
    /// messages and the value), and never read back.
    Read(Read<C>),
    /// Anything else, read back too: by the second function.
    ReadBack(Read<C>, fn(&C) -> JsValue),
}

/// Reads a key's value into the config; the `&str` names it in messages.
type Read<C> = fn(&mut C, &str, &JsValue) -> JsResult<()>;

/// What a number key takes, as messages say it (`a number from 0 to 1`),
/// and for a whole number the largest that the binding converts (the core
/// checks the real range, which the text states). Keys refer to one by
/// reference, which keeps the tables small.
pub(crate) struct Takes {
    text: &'static str,
    max: u32,
}

impl Takes {
    /// Any number.
    pub(crate) const fn number(text: &'static str) -> Takes {
        Takes {
            text,
            max: u32::MAX,
        }
    }

    /// A whole number from 0 to `max`.
    pub(crate) const fn whole(max: u32, text: &'static str) -> Takes {
        Takes { text, max }
    }

    /// What messages say it takes.
    pub(crate) const fn text(&self) -> &'static str {
        self.text
    }
}

impl<C> Key<C> {
    /// A number stored as `f32`.
    pub(crate) const fn f32(
        name: &'static str,
        takes: &'static Takes,
        field: fn(&mut C) -> &mut f32,
    ) -> Self {
        Key {
            name,
            value: Value::F32(field, takes),
        }
    }

    /// A number stored as `f64`.
    pub(crate) const fn f64(
        name: &'static str,
        takes: &'static Takes,
        field: fn(&mut C) -> &mut f64,
    ) -> Self {
        Key {
            name,
            value: Value::F64(field, takes),
        }
    }

    /// A whole number stored as `u32`.
    pub(crate) const fn u32(
        name: &'static str,
        takes: &'static Takes,
        field: fn(&mut C) -> &mut u32,
    ) -> Self {
        Key {
            name,
            value: Value::U32(field, takes),
        }
    }

    /// `true` or `false`.
    pub(crate) const fn bool(name: &'static str, field: fn(&mut C) -> &mut bool) -> Self {
        Key {
            name,
            value: Value::Bool(field),
        }
    }

    /// A key read by hand, never read back.
    pub(crate) const fn read(name: &'static str, read: Read<C>) -> Self {
        Key {
            name,
            value: Value::Read(read),
        }
    }

    /// A key read and read back by hand.
    pub(crate) const fn read_back(
        name: &'static str,
        read: Read<C>,
        write: fn(&C) -> JsValue,
    ) -> Self {
        Key {
            name,
            value: Value::ReadBack(read, write),
        }
    }

    /// Reads the value `v` of this key (named `k` in messages) into `c`.
    fn read_into(&self, c: &mut C, k: &str, v: &JsValue) -> JsResult<()> {
        match self.value {
            Value::F32(field, t) => *field(c) = number(k, v, t.text)? as f32,
            Value::F64(field, t) => *field(c) = number(k, v, t.text)?,
            Value::U32(field, t) => *field(c) = whole(k, v, 0.0, t.max as f64, t.text)? as u32,
            Value::Bool(field) => *field(c) = boolean(k, v)?,
            Value::Read(read) | Value::ReadBack(read, _) => read(c, k, v)?,
        }
        Ok(())
    }
}

impl<C: Copy> Options<C> {
    /// Reads the options object `v` (named `what` in messages: `options`,
    /// `color`, …) over `c`: `undefined` and `null` leave `c` as it is.
    /// Values are named by their keys alone in messages (`gain = …`).
    pub(crate) fn read(&self, v: &JsValue, what: &str, c: &mut C) -> JsResult<()> {
        if self.check(v, what)? {
            self.apply(v, None, c)?;
        }
        Ok(())
    }

    /// Like [`Self::read`] for an object nested under the key `what`, whose
    /// values are named `what.key` in messages.
    pub(crate) fn read_nested(&self, v: &JsValue, what: &str, c: &mut C) -> JsResult<()> {
        if self.check(v, what)? {
            self.apply(v, Some(what), c)?;
        }
        Ok(())
    }

    /// A nested config that can be off (the pointer's `dwell`, …):
    /// `false`/`null` → off, `true` → `current` or `default`, an object →
    /// its keys over `current` or `default`.
    pub(crate) fn read_switch(
        &self,
        v: &JsValue,
        what: &str,
        current: Option<C>,
        default: C,
    ) -> JsResult<Option<C>> {
        let Some(object) = switch(v, what)? else {
            return Ok(None);
        };
        let mut c = current.unwrap_or(default);
        if object {
            self.read_nested(v, what, &mut c)?;
        }
        Ok(Some(c))
    }

    /// The config as an object with every key.
    pub(crate) fn object(&self, mut c: C) -> Object {
        let o = Object::new();
        for key in self.0 {
            let v = match key.value {
                Value::F32(field, _) => (*field(&mut c)).into(),
                Value::F64(field, _) => (*field(&mut c)).into(),
                Value::U32(field, ..) => (*field(&mut c)).into(),
                Value::Bool(field) => (*field(&mut c)).into(),
                Value::Read(_) => JsValue::UNDEFINED,
                Value::ReadBack(_, write) => write(&c),
            };
            put(&o, key.name, v);
        }
        o
    }

    /// The last of the table's keys that the object `obj` (named `what`)
    /// does not have (`undefined`), for a config without defaults.
    ///
    /// # Errors
    ///
    /// Throws as [`get`] does when a key could not be read.
    pub(crate) fn last_missing(&self, obj: &JsValue, what: &str) -> JsResult<Option<&'static str>> {
        let mut missing = None;
        for k in names(self) {
            if get(obj, k, &format!("{what}.{k}"))?.is_undefined() {
                missing = Some(k);
            }
        }
        Ok(missing)
    }

    /// [`Self::object`] for a config that can be off: `null` when off.
    pub(crate) fn object_or_null(&self, c: Option<C>) -> JsValue {
        c.map_or(JsValue::NULL, |c| self.object(c).into())
    }

    /// Whether `v` is an options object (`false` for `undefined` and `null`);
    /// an error if it is something else or has a key not in the table.
    fn check(&self, v: &JsValue, what: &str) -> JsResult<bool> {
        if v.is_undefined() || v.is_null() {
            return Ok(false);
        }
        check_keys(v, what, self)?;
        Ok(true)
    }

    /// Reads each key of the table that `obj` has (not `undefined`), in the
    /// table's order, naming it `prefix.key` in messages.
    fn apply(&self, obj: &JsValue, prefix: Option<&str>, c: &mut C) -> JsResult<()> {
        each_given(obj, prefix, self, &mut |i, k, v| match self.0.get(i) {
            Some(key) => key.read_into(c, k, v),
            None => Ok(()),
        })
    }
}

/// Calls `read` with the index, the name for messages (`prefix.name`) and
/// the value of each key of `table` that `obj` has (not `undefined`), in
/// the table's order. Apart from `read`, the same for every config.
fn each_given(
    obj: &JsValue,
    prefix: Option<&str>,
    table: &dyn Names,
    read: &mut dyn FnMut(usize, &str, &JsValue) -> JsResult<()>,
) -> JsResult<()> {
    for (i, name) in names(table).enumerate() {
        let path = prefix.map(|p| format!("{p}.{name}"));
        let path = path.as_deref().unwrap_or(name);
        let v = get(obj, name, path)?;
        if !v.is_undefined() {
            read(i, path, &v)?;
        }
    }
    Ok(())
}

/// Sets the property `name` of `o`. Not inlined: it would be copied into
/// each config's [`Options::object`] (1.7 KB of the module).
#[inline(never)]
fn put(o: &Object, name: &str, v: JsValue) {
    set(o, &JsValue::from_str(name), v);
}

/// What a nested config that can be off was given: `None` for off
/// (`false`/`null`), `Some(false)` for `true` (no keys), `Some(true)` for an
/// object.
fn switch(v: &JsValue, what: &str) -> JsResult<Option<bool>> {
    if v.is_null() || v.as_bool() == Some(false) {
        Ok(None)
    } else if v.as_bool() == Some(true) {
        Ok(Some(false))
    } else if is_object(v) {
        Ok(Some(true))
    } else {
        Err(not_allowed(
            what,
            v,
            "an object, true (the defaults), or false / null (off)",
        ))
    }
}

/// The key names of a table, whatever its config type: the checks of an
/// object's keys then exist once, not once per config.
trait Names {
    /// The name of key `i`, `None` past the last.
    fn name(&self, i: usize) -> Option<&'static str>;
}

impl<C> Names for Options<C> {
    fn name(&self, i: usize) -> Option<&'static str> {
        self.0.get(i).map(|k| k.name)
    }
}

/// The names of `table`'s keys, in order.
fn names(table: &dyn Names) -> impl Iterator<Item = &'static str> + '_ {
    (0..).map_while(|i| table.name(i))
}

/// Checks that `v` is a plain object whose own keys are all in `table`.
fn check_keys(v: &JsValue, what: &str, table: &dyn Names) -> JsResult<()> {
    if !is_object(v) {
        return Err(JsError::new(&format!(
            "{what} must be an object such as {{ {}: … }}, not {}",
            table.name(0).unwrap_or("key"),
            describe(v)
        )));
    }
    for key in own_keys(v, what)? {
        if !names(table).any(|k| k == key) {
            return Err(unknown_key(&key, what, &names(table).collect::<Vec<_>>()));
        }
    }
    Ok(())
}

/// `unknown option 'dwell.timeMS': did you mean 'timeMs'? the known keys of
/// dwell are …`.
fn unknown_key(key: &str, what: &str, known: &[&str]) -> JsError {
    let hint = known
        .iter()
        .map(|k| {
            (
                distance(&key.to_ascii_lowercase(), &k.to_ascii_lowercase()),
                k,
            )
        })
        .min()
        .filter(|(d, _)| *d <= 2)
        .map(|(_, k)| format!("did you mean '{k}'? "))
        .unwrap_or_default();
    let (prefix, of) = if what == "options" {
        (String::new(), "options".to_string())
    } else {
        (format!("{what}."), format!("keys of {what}"))
    };
    JsError::new(&format!(
        "unknown option '{prefix}{key}': {hint}the known {of} are {}",
        known.join(", ")
    ))
}

/// Levenshtein distance, for "did you mean" hints.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}
