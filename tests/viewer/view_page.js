// Opens a results page (lib/texture/results_page.h) from the file system in headless Chromium,
// waits for its views, takes a screenshot and checks that
//   - the page logged no error (console errors, uncaught exceptions, failed loads), and
//   - every <model-viewer> drew something: inside its box, enough pixels differ from its
//     background colour;
//   - every <img> loaded (a page of images only, as auv-eval writes, has no views to wait for).
// Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe: JSON messages
// ended by a NUL byte on file descriptors 3 and 4), so no npm package is needed.
//
//   - with --check-transfer, on the pages with a transfer table (one at least), every hybrid of it (geometry G in texture T, G != T)
//     wears T's colours: the mean colour of what it drew is nearer to T-in-T's than to G-in-G's.
//
// usage: node view_page.js PAGE.html SCREENSHOT.png [PAGE.html SCREENSHOT.png ...] [--chromium PATH]
//                          [--width PX] [--timeout S (per page)] [--check-transfer]
// Several pages are opened one after the other in one browser (its start is a good part of the time).
// Exit status 0: all views drew; 1: a check failed (each problem on stderr); 2: bad usage.
'use strict';
const {spawn} = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  if (at < 0) return fallback;
  const value = args[at + 1];
  args.splice(at, 2);
  return value;
};
const chromium = option('--chromium', 'chromium');
const width = Number(option('--width', '1400'));
const timeoutSeconds = Number(option('--timeout', '60'));
const checkTransfer = args.includes('--check-transfer');
if (checkTransfer) args.splice(args.indexOf('--check-transfer'), 1);
if (args.length === 0 || args.length % 2 !== 0) {
  console.error('usage: node view_page.js PAGE.html SCREENSHOT.png [PAGE.html SCREENSHOT.png ...] [--chromium PATH] ' +
                '[--width PX] [--timeout S] [--check-transfer]');
  process.exit(2);
}
const pages = [];
for (let i = 0; i < args.length; i += 2) pages.push([path.resolve(args[i]), path.resolve(args[i + 1])]);
for (const [pagePath] of pages) {
  if (!fs.existsSync(pagePath)) {
    console.error(pagePath + ': no such page');
    process.exit(2);
  }
}

// A view drew when at least this share of its box differs from the background by more than
// kTolerance in some channel (the page's own borders and anti-aliasing stay far below it).
const kDrawnShare = 0.02;
const kTolerance = 24;

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'auvnet-viewer-'));
const browser = spawn(chromium, [
  '--headless=new', '--remote-debugging-pipe', '--no-sandbox', '--no-first-run', '--no-default-browser-check',
  // WebGL without a GPU: ANGLE on SwiftShader, the software renderer Chromium ships.
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-sandbox',
  '--user-data-dir=' + profile, '--window-size=' + width + ',900', 'about:blank',
], {stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe']});
let browserLog = '';
browser.stderr.on('data', (chunk) => { browserLog = (browserLog + chunk).slice(-4000); });

const problems = [];
let current = '';  // the page being checked, named in its problems
// A problem of the current page; long ones are cut (a stack quotes the viewer's data: URL).
const report = (text) => problems.push(current + ': ' + (text.length > 400 ? text.slice(0, 400) + ' ...' : text));
let finished = false;
function finish(status) {
  if (finished) return;
  finished = true;
  for (const p of problems) console.error('view_page: ' + p);
  process.exitCode = status;
  // The profile is removed once the browser has gone (a live one still writes into it); a failure
  // to remove it is reported but never hides the status.
  const cleanUp = () => {
    try {
      fs.rmSync(profile, {recursive: true, force: true, maxRetries: 5});
    } catch (error) {
      console.error('view_page: could not remove ' + profile + ': ' + error.message);
    }
    process.exit(status);
  };
  if (browser.exitCode !== null || browser.signalCode !== null) return cleanUp();
  browser.once('exit', cleanUp);
  browser.kill('SIGKILL');
  setTimeout(cleanUp, 5000).unref();
}
browser.on('error', (error) => {
  problems.push('cannot start ' + chromium + ': ' + error.message);
  finish(1);
});
browser.on('exit', (code) => {
  if (finished) return;
  problems.push('chromium exited (' + code + ') before the checks ended; its last output:\n' + browserLog);
  finish(1);
});
const overall = setTimeout(() => {
  problems.push('gave up after ' + timeoutSeconds * pages.length + ' s; the browser said:\n' + browserLog);
  finish(1);
}, timeoutSeconds * 1000 * pages.length);

// The protocol: numbered commands, replies matched by id, events handed to listeners.
const toBrowser = browser.stdio[3], fromBrowser = browser.stdio[4];
let nextId = 1, pending = new Map(), listeners = [], buffered = '';
fromBrowser.on('data', (chunk) => {
  buffered += chunk.toString('utf8');
  let end;
  while ((end = buffered.indexOf('\0')) >= 0) {
    const message = JSON.parse(buffered.slice(0, end));
    buffered = buffered.slice(end + 1);
    if (message.id && pending.has(message.id)) {
      const {resolve, reject, method} = pending.get(message.id);
      pending.delete(message.id);
      if (message.error) reject(new Error(method + ': ' + message.error.message));
      else resolve(message.result);
    } else if (message.method) {
      for (const listener of listeners) listener(message);
    }
  }
});
function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  toBrowser.write(JSON.stringify({id, method, params, sessionId}) + '\0');
  return new Promise((resolve, reject) => pending.set(id, {resolve, reject, method}));
}
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

let hybridsChecked = 0;

async function check(pagePath, screenshotPath) {
  current = path.relative(process.cwd(), pagePath);
  const {targetId} = await send('Target.createTarget', {url: 'about:blank'});
  const {sessionId} = await send('Target.attachToTarget', {targetId, flatten: true});
  const page = (method, params) => send(method, params, sessionId);
  listeners.push((m) => {
    if (m.sessionId !== sessionId) return;
    if (m.method === 'Runtime.consoleAPICalled' && (m.params.type === 'error' || m.params.type === 'assert')) {
      report('console error: ' + m.params.args.map((a) => a.value ?? a.description).join(' '));
    } else if (m.method === 'Runtime.exceptionThrown') {
      const d = m.params.exceptionDetails;
      report('uncaught: ' + ((d.exception && d.exception.description) || d.text));
    } else if (m.method === 'Log.entryAdded' && m.params.entry.level === 'error') {
      report('browser error: ' + m.params.entry.text + (m.params.entry.url ? ' (' + m.params.entry.url + ')' : ''));
    }
  });
  await page('Runtime.enable');
  await page('Log.enable');
  await page('Page.enable');
  await page('Emulation.setDeviceMetricsOverride', {width, height: 900, deviceScaleFactor: 1, mobile: false});
  await page('Page.navigate', {url: 'file://' + pagePath});

  const evaluate = async (expression) => {
    const reply = await page('Runtime.evaluate', {expression, returnByValue: true, awaitPromise: true});
    if (reply.exceptionDetails) throw new Error('in the page: ' + reply.exceptionDetails.text + ' ' + expression);
    return reply.result.value;
  };
  // The page's script counts its views, those shown and those that failed.
  let state;
  for (;;) {
    state = await evaluate(`document.readyState !== 'complete' ? null :
        JSON.stringify(window.auvnetPage || {views: document.querySelectorAll('model-viewer').length, shown: 0, failures: []})`);
    state = state && JSON.parse(state);
    if (state && state.shown + state.failures.length === state.views) break;
    await sleep(250);
  }
  if (state.failures.length) report(state.failures.length + ' of ' + state.views + ' views failed');
  const images = await evaluate('[...document.images].map((i) => [i.getAttribute("src"), i.complete && i.naturalWidth > 0])');
  for (const [src, loaded] of images) if (!loaded) report('image ' + src + ' did not load');

  // The views held still (a turning view redraws every frame, and software WebGL on a busy
  // machine makes each frame slow), the whole page in one viewport so that every view renders
  // (model-viewer draws only the visible ones), then a few frames for the last ones to show.
  await evaluate('document.querySelectorAll("model-viewer").forEach((view) => { view.autoRotate = false; })');
  const height = await evaluate('Math.ceil(document.documentElement.scrollHeight)');
  await page('Emulation.setDeviceMetricsOverride', {width, height, deviceScaleFactor: 1, mobile: false});
  await evaluate('new Promise((done) => setTimeout(done, 500))');
  await evaluate('new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))');
  const shot = await page('Page.captureScreenshot', {format: 'png'});
  fs.writeFileSync(screenshotPath, Buffer.from(shot.data, 'base64'));

  // The screenshot is decoded by the page itself (a data: image drawn on a canvas is readable),
  // then each view's box is compared with the view's own background colour.
  const drawn = await evaluate(`(async () => {
    const image = new Image();
    image.src = 'data:image/png;base64,${shot.data}';
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width, canvas.height = image.height;
    const context = canvas.getContext('2d', {willReadFrequently: true});
    context.drawImage(image, 0, 0);
    const views = [...document.querySelectorAll('model-viewer')];
    return views.map((view) => {
      const box = view.getBoundingClientRect();
      const background = getComputedStyle(view).backgroundColor.match(/\\d+/g).map(Number);
      const x = Math.round(box.left + 4), y = Math.round(box.top + 4);
      const w = Math.round(box.width - 8), h = Math.round(box.height - 8);
      const pixels = context.getImageData(x, y, w, h).data;
      let differing = 0;
      const sum = [0, 0, 0];
      for (let i = 0; i < pixels.length; i += 4) {
        if (Math.abs(pixels[i] - background[0]) > ${kTolerance} || Math.abs(pixels[i + 1] - background[1]) > ${kTolerance} ||
            Math.abs(pixels[i + 2] - background[2]) > ${kTolerance}) {
          ++differing;
          for (let c = 0; c < 3; ++c) sum[c] += pixels[i + c];
        }
      }
      return {name: view.getAttribute('alt'), geometry: view.dataset.geometry, texture: view.dataset.texture,
              share: differing / (w * h), mean: sum.map((s) => s / Math.max(1, differing)), box: [x, y, w, h]};
    });
  })()`);
  for (const view of drawn) {
    const line = `${view.name}: ${(100 * view.share).toFixed(1)} % of its box drawn (box ${view.box.join(' ')})`;
    if (view.share < kDrawnShare) report(line + ', under ' + 100 * kDrawnShare + ' %');
    else console.log(line);
  }
  if (checkTransfer && drawn.some((v) => v.texture)) {
    const cell = (g, t) => drawn.find((v) => v.geometry === g && v.texture === t);
    const distance = (a, b) => Math.hypot(...a.mean.map((m, c) => m - b.mean[c]));
    const hybrids = drawn.filter((v) => v.texture && v.texture !== v.geometry);
    hybridsChecked += hybrids.length;
    for (const hybrid of hybrids) {
      const own = cell(hybrid.geometry, hybrid.geometry), other = cell(hybrid.texture, hybrid.texture);
      if (!own || !other) {
        report(hybrid.name + ': the table lacks ' + hybrid.geometry + ' or ' + hybrid.texture + ' in its own texture');
        continue;
      }
      const line = `${hybrid.name}: mean colour ${hybrid.mean.map(Math.round).join(' ')}, ` +
                   `${distance(hybrid, other).toFixed(0)} from ${other.name}'s, ${distance(hybrid, own).toFixed(0)} from ${own.name}'s`;
      if (distance(hybrid, other) >= distance(hybrid, own)) report(line + ': it does not wear its texture');
      else console.log(line);
    }
  }
  if (!drawn.length && !images.length) report('the page shows neither views nor images');
  console.log(`${current}: ${drawn.length} views, ${state.shown} shown, ${images.length} images, screenshot ` +
              `${screenshotPath} (${width} x ${height})`);
  await send('Target.closeTarget', {targetId});
}

async function main() {
  for (const [pagePath, screenshotPath] of pages) await check(pagePath, screenshotPath);
  if (checkTransfer && hybridsChecked === 0) problems.push('--check-transfer: no page has hybrids (G in T, G != T)');
  clearTimeout(overall);
  finish(problems.length ? 1 : 0);
}
main().catch((error) => {
  problems.push(error.message);
  finish(1);
});
