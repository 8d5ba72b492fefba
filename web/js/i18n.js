// The page in the visitor's language. The page is written in English; every
// text and label the page shows is translated as it appears (a
// MutationObserver), through the solver's catalogue of that language
// (i18n/<language>.json, read by crates/page/src/i18n.rs). What is data, not
// text (names a user typed, CSV headers), sits under translate="no". The
// choice is remembered; a first visit takes the browser's language.

import { $ } from "./util.js";

const LANGUAGE_KEY = "moorlab.language";
const ATTRIBUTES = ["aria-label", "title", "placeholder", "aria-valuetext"];
/** Strings kept translated; past this many (the status line changes every frame) the cache starts again. */
const CACHE_SIZE = 4000;

export const i18n = {
  setupLanguage() {
    const languages = this.wasm.languages();
    const codes = languages.map(([code]) => code);
    let stored = null;
    try {
      stored = localStorage.getItem(LANGUAGE_KEY);
    } catch {
      // Storage disabled: the browser's language each time.
    }
    const browser = (navigator.languages ?? [navigator.language]).map((l) => l.slice(0, 2)).find((l) => codes.includes(l));
    const select = $("language");
    for (const [code, name] of languages) {
      const o = document.createElement("option");
      o.value = code;
      o.textContent = name;
      o.lang = code;
      select.append(o);
    }
    select.addEventListener("change", () => this.setLanguage(select.value, true));
    // Node → the English it showed, and the translation written over it.
    this.english = new WeakMap();
    this.written = new WeakMap();
    this.misses = new Set();
    this.observer = new MutationObserver((records) => {
      for (const r of records) {
        if (r.type === "attributes") this.translateAttribute(r.target, r.attributeName);
        else if (r.type === "characterData") this.translateText(r.target);
        else for (const n of r.addedNodes) this.translateTree(n);
      }
    });
    this.setLanguage(codes.includes(stored) ? stored : browser ?? "en", false);
    this.observer.observe(document.documentElement, { subtree: true, childList: true, characterData: true, attributes: true, attributeFilter: ATTRIBUTES });
  },

  setLanguage(language, remember) {
    this.language = language;
    this.translator?.free();
    this.translator = new this.wasm.Translator(language);
    this.cache = new Map();
    document.documentElement.lang = language;
    $("language").value = language;
    if (remember) {
      try {
        localStorage.setItem(LANGUAGE_KEY, language);
      } catch {
        // Storage disabled: not remembered.
      }
    }
    this.translateTree(document.documentElement);
    // The canvases' text is drawn in the language too.
    this.plotsStale = true;
    this.dirty = true;
    this.sweepShown = -1;
  },

  /** `text` in the page's language; a string the catalogue lacks stays English and is noted in `misses`. */
  t(text) {
    if (this.language === "en" || !text) return text;
    let out = this.cache.get(text);
    if (out !== undefined) return out;
    out = this.translator.translate(text);
    if (out === undefined) {
      if (!this.wasm.is_inert(text) && !this.translator.is_translation(text)) this.misses.add(text);
      out = text;
    }
    if (this.cache.size > CACHE_SIZE) this.cache.clear();
    this.cache.set(text, out);
    return out;
  },

  /**
   * Whether `node` is data, not text: under translate="no", a script, or
   * gone from the page by now (as the plots' measuring span is, which held
   * text the plots had translated).
   */
  untranslated(node) {
    const el = node.nodeType === Node.ELEMENT_NODE ? node : node.parentElement;
    if (!el?.isConnected) return true;
    return Boolean(el.closest('[translate="no"], script, style'));
  },

  translateTree(root) {
    if (root.nodeType === Node.TEXT_NODE) return this.translateText(root);
    if (root.nodeType !== Node.ELEMENT_NODE) return;
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_ELEMENT | NodeFilter.SHOW_TEXT);
    for (let n = root; n; n = walker.nextNode()) {
      if (n.nodeType === Node.TEXT_NODE) this.translateText(n);
      else for (const a of ATTRIBUTES) if (n.hasAttribute(a)) this.translateAttribute(n, a);
    }
  },

  translateText(node) {
    if (this.untranslated(node)) return;
    const now = node.data;
    // What is there is the translation written, or the page's own English.
    const english = this.written.has(node) && now === this.written.get(node) ? this.english.get(node) : now;
    const shown = this.t(english);
    this.english.set(node, english);
    this.written.set(node, shown);
    if (shown !== now) node.data = shown;
  },

  translateAttribute(el, name) {
    if (this.untranslated(el) || !el.hasAttribute(name)) return;
    const now = el.getAttribute(name);
    const english = this.english.get(el) ?? {};
    const written = this.written.get(el) ?? {};
    if (!(name in written) || now !== written[name]) english[name] = now;
    written[name] = this.t(english[name]);
    this.english.set(el, english);
    this.written.set(el, written);
    if (written[name] !== now) el.setAttribute(name, written[name]);
  },
};
