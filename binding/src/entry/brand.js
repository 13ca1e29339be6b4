// The wasm package's JS entry (scripts/wasm-entry.mjs copies this into vertebra.js for the web
// and nodejs targets, around the generated glue, now vertebra_glue.js).
//
// wasm-bindgen's classes trust `this`: `Design.prototype.free.call(workspace)` frees a Workspace
// as a Design, `step.call({__wbg_ptr: 2 ** 31})` reads arbitrary memory, and after `free()` a
// call says "null pointer passed to rust". Here every class is wrapped by one whose instances
// hold their glue object in a WeakMap (only genuine instances are in it), so a method checks
// `this` first and throws a TypeError naming the class for a foreign one, and says
// "<Class> was freed" after free(). Calls are not re-entrant: a getter or Proxy trap of an
// argument that calls the module again gets an Error (which the module reports as the field
// that could not be read) instead of re-entering Rust while it is reading that argument.

function wrapModule(glue) {
  const out = {};
  let busy = null;
  const enter = (what, f) => {
    if (busy !== null) {
      throw new Error(
        `${what}: called from inside ${busy} (a getter or Proxy trap of its argument); vertebra calls are not re-entrant`,
      );
    }
    busy = what;
    try {
      return f();
    } finally {
      busy = null;
    }
  };

  // glue class -> { name, wrapper, inner: WeakMap<wrapper, glue object>, freed: WeakSet }
  const classes = new Map();
  const isClass = (f) =>
    typeof f === "function" && f.prototype && typeof f.prototype.free === "function";

  const a = (name) => (/^[AEIOU]/i.test(name) ? `an ${name}` : `a ${name}`);
  const kind = (x) => {
    if (x === null || x === undefined) return String(x);
    if (typeof x !== "object" && typeof x !== "function") return a(typeof x);
    for (const c of classes.values()) if (c.inner.has(x) || c.freed.has(x)) return a(c.name);
    return typeof x === "function" ? "a function" : "an object that is not a vertebra handle";
  };

  const adopt = (value) => {
    if (value === null || typeof value !== "object") return value;
    for (const [G, c] of classes) {
      if (value instanceof G) {
        const w = Object.create(c.wrapper.prototype);
        c.inner.set(w, value);
        return w;
      }
    }
    return value;
  };

  const unwrap = (arg) => {
    if (arg === null || typeof arg !== "object") return arg;
    for (const c of classes.values()) {
      const g = c.inner.get(arg);
      if (g !== undefined) return g;
    }
    return arg;
  };

  function wrapClass(name, G) {
    const c = { name, inner: new WeakMap(), freed: new WeakSet() };
    const own = (self, method) => {
      const g = c.inner.get(self);
      if (g !== undefined) return g;
      if (c.freed.has(self)) {
        throw new Error(`this: ${name} was freed (${name}.${method}() called after free())`);
      }
      throw new TypeError(
        `this: ${name}.prototype.${method} called on ${kind(self)}, not on ${a(name)}`,
      );
    };
    const wrapper = {
      [name]: class {
        constructor(...args) {
          const g = enter(`new ${name}`, () => new G(...args.map(unwrap)));
          c.inner.set(this, g);
        }
      },
    }[name];
    c.wrapper = wrapper;
    const free = function free() {
      const g = c.inner.get(this);
      if (g === undefined) {
        if (c.freed.has(this)) return; // a second free() does nothing, as in the glue
        own(this, "free");
      }
      enter(`${name}.free`, () => {
        c.inner.delete(this);
        c.freed.add(this);
        g.free();
      });
    };
    for (const key of Reflect.ownKeys(G.prototype)) {
      if (key === "constructor" || key === "__destroy_into_raw") continue;
      const label = typeof key === "symbol" ? key.description : key;
      if (key === "free" || G.prototype[key] === G.prototype.free) {
        Object.defineProperty(wrapper.prototype, key, { value: free, writable: true, configurable: true });
        continue;
      }
      const d = Object.getOwnPropertyDescriptor(G.prototype, key);
      const call = (self, f) => {
        const g = own(self, label);
        return adopt(enter(`${name}.${label}`, () => f(g)));
      };
      const nd = { configurable: true, enumerable: d.enumerable };
      if (typeof d.value === "function") {
        nd.writable = true;
        nd.value = {
          [label](...args) {
            return call(this, (g) => g[key](...args.map(unwrap)));
          },
        }[label];
      } else {
        if (d.get) nd.get = function () { return call(this, (g) => g[key]); };
        if (d.set) nd.set = function (x) { call(this, (g) => { g[key] = unwrap(x); }); };
      }
      Object.defineProperty(wrapper.prototype, key, nd);
    }
    for (const key of Reflect.ownKeys(G)) {
      if (["length", "name", "prototype", "__wrap"].includes(key)) continue;
      const f = G[key];
      if (typeof f !== "function") continue;
      wrapper[key] = {
        [key](...args) {
          return adopt(enter(`${name}.${String(key)}`, () => f.apply(G, args.map(unwrap))));
        },
      }[key];
    }
    classes.set(G, c);
    return wrapper;
  }

  for (const [key, value] of Object.entries(glue)) {
    if (isClass(value)) out[key] = wrapClass(key, value);
  }
  for (const [key, value] of Object.entries(glue)) {
    if (key in out) continue;
    if (typeof value !== "function" || key === "default" || key === "initSync" || key.startsWith("__")) {
      out[key] = value;
      continue;
    }
    out[key] = {
      [key](...args) {
        return adopt(enter(key, () => value(...args.map(unwrap))));
      },
    }[key];
  }
  return out;
}
