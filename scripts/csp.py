#!/usr/bin/env python3
"""Trunk post-build hook: allows exactly the page's inline scripts.

Trunk writes one inline <script type="module"> that loads the wasm module.
Its text changes with every build (it names the hashed files), so its
SHA-256 goes into the Content-Security-Policy meta tag here, after the
build: script-src becomes 'self' 'wasm-unsafe-eval' 'sha256-…', and no
other inline script can run. Reads and rewrites $TRUNK_STAGING_DIR/index.html.
"""
import base64, hashlib, os, re, sys

path = os.path.join(os.environ.get("TRUNK_STAGING_DIR", "dist"), "index.html")
html = open(path, encoding="utf-8").read()
inline = [m.group(2) for m in re.finditer(r"<script(?![^>]*\bsrc=)([^>]*)>(.*?)</script>", html, re.S)]
hashes = " ".join("'sha256-%s'" % base64.b64encode(hashlib.sha256(s.encode("utf-8")).digest()).decode() for s in inline)
directive = "script-src 'self' 'wasm-unsafe-eval'"
if html.count(directive) != 1:
    sys.exit(f"csp.py: expected one \"{directive}\" in {path}")
html = html.replace(directive, f"{directive} {hashes}".rstrip())
open(path, "w", encoding="utf-8").write(html)
print(f"csp.py: {len(inline)} inline script(s) allowed by hash")
