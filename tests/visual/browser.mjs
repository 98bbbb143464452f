// Launches Debian's Chromium headless through playwright-core, and records
// everything a page does wrong, for render_gltf.mjs and check_report.mjs.
//
// playwright-core brings no browser and downloads none; executablePath points at
// /usr/bin/chromium (override: ODYN_CHROMIUM). Playwright gives every launch a
// fresh temporary profile (its own --user-data-dir), removed on close.
import { requireFrom } from './deps.mjs';

export const CHROMIUM = process.env.ODYN_CHROMIUM || '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',                     // we run as root
  '--disable-gpu',                    // no GPU on the test machines ...
  '--use-gl=angle',                   // ... so WebGL goes through ANGLE
  '--use-angle=swiftshader',          // on SwiftShader, the CPU Vulkan/GL backend
  '--enable-unsafe-swiftshader',      // which Chromium >= 137 allows for WebGL only with this
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',  // without these three, Chromium's own
  '--disable-component-update',       // connections to the (closed) network get
  '--disable-sync',                   // refused and logged as errors
];

export async function launch(nodeModules) {
  const { chromium } = requireFrom(nodeModules)('playwright-core');
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    timeout: 60000,
  });
  return browser;
}

// Collects page errors, console errors (and warnings when asked) and failed or
// refused requests: any of them fails a check.
export function watchPage(page, { warningsFail = false } = {}) {
  const problems = [];
  const notes = [];
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  page.on('console', (msg) => {
    const type = msg.type();
    const where = msg.location()?.url ? ` (${msg.location().url}:${msg.location().lineNumber})` : '';
    if (type === 'error' || (warningsFail && type === 'warning')) problems.push(`console ${type}: ${msg.text()}${where}`);
    else if (type === 'warning') notes.push(`console warning: ${msg.text()}${where}`);
  });
  page.on('requestfailed', (req) => problems.push(`request failed: ${req.url()} (${req.failure()?.errorText})`));
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()} for ${res.url()}`);
  });
  page.on('crash', () => problems.push('page crashed'));
  return { problems, notes };
}
