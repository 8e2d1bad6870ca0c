// The HTTP headers the page needs, in one place: the server behind
// `npm start` (serve.mjs) sends them, and the build writes them to
// dist/_headers for static hosts that read that file (Netlify, Cloudflare
// Pages); docs/development.md says what other hosts need.
//
// The page's own <meta> CSP (www/index.html) repeats the policy's fetch
// directives for hosts that send no headers at all; frame-ancestors cannot
// be set from a <meta> and needs the header.

/**
 * The Content-Security-Policy: nothing remote, wasm allowed, no inline script
 * or style, no form submitted anywhere (the page posts none).
 */
export const CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "connect-src 'self'",
  "img-src 'self' data: blob:",
  "media-src 'self' blob: mediastream:",
  "style-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
  "frame-ancestors 'self'",
].join('; ');

/**
 * Permissions-Policy: the camera for this origin only (an embedding page of
 * another origin must delegate it with `<iframe allow="camera">`), and none of
 * the other powerful features, which the page never uses.
 */
export const PERMISSIONS_POLICY = [
  'camera=(self)',
  'microphone=()',
  'geolocation=()',
  'display-capture=()',
  'usb=()',
  'serial=()',
  'hid=()',
  'payment=()',
].join(', ');

/** Headers sent with every response. */
export const SECURITY_HEADERS = {
  'Content-Security-Policy': CSP,
  'Permissions-Policy': PERMISSIONS_POLICY,
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'Cache-Control': 'no-store',
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'no-referrer',
};

/**
 * The `_headers` file of static hosts (one path pattern, then its headers
 * indented): every path gets the security headers. Caching is left to the
 * host there, since a static host versions its deploys.
 */
export function headersFile() {
  const lines = ['# Written by scripts/build.mjs from scripts/headers.mjs; do not edit.', '/*'];
  for (const [name, value] of Object.entries(SECURITY_HEADERS)) {
    if (name !== 'Cache-Control') lines.push(`  ${name}: ${value}`);
  }
  return `${lines.join('\n')}\n`;
}
