// The README's pictures of `fwdkin view`, taken in headless Chromium:
//
//   AMENT_PREFIX_PATH=/path/to/prefix npm run screenshots [OUT]  # from this folder
//
// AMENT_PREFIX_PATH: a prefix holding `share/example-robot-data/` (e.g.
// `cmeel.prefix` of the example-robot-data wheel on PyPI, or a ROS 2
// install), for the Panda's and Talos's meshes; without it the Panda's
// meshes are placeholders and the humanoid is the synthetic humanoid32 skeleton.
// Writes OUT/view-*.png (default: target/images at the repository root;
// pngquant-compressed when pngquant is installed), never over the committed
// pictures: to update those, `cp target/images/view-*.png docs/images/`.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { startViewer, launchBrowser, repoRoot } from './harness.mjs';

const out = path.resolve(process.argv[2] ?? path.join(repoRoot, 'target/images'));
mkdirSync(out, { recursive: true });
const share = process.env.AMENT_PREFIX_PATH && `${process.env.AMENT_PREFIX_PATH.split(':')[0]}/share`;
const talos = share && `${share}/example-robot-data/robots/talos_data/robots/talos_full_v2.urdf`;

const shots = [
  {
    name: 'view-panda',
    model: `${repoRoot}/crates/fwdkin/tests/data/robots/panda.urdf`,
    args: [],
    query: '?q=0.3,-0.4,0,-2.2,0,1.9,0.8&frame=panda_hand',
  },
  { name: 'view-puma560', model: 'builtin:puma560', args: [], query: '?q=0.5,-0.6,0.9,0.4,0.8,0.3&frame=tool' },
  talos && existsSync(talos)
    ? { name: 'view-humanoid', model: talos, args: [], query: '' }
    : { name: 'view-humanoid', model: `${repoRoot}/crates/fwdkin/tests/data/urdf/humanoid32.urdf`, args: [], query: '' },
];

const browser = await launchBrowser(chromium);
try {
  for (const s of shots) {
    const v = await startViewer(s.model, s.args);
    const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
    await page.goto(v.url + s.query);
    await page.waitForSelector('body[data-ready="1"]', { timeout: 60000 });
    await page.waitForFunction(() => (document.body.dataset.meshesPending || '0') === '0', null, { timeout: 60000 });
    await page.click('#fit');
    await page.evaluate(() => document.getElementById('panel').scrollTo(0, 0));
    await page.waitForTimeout(500);
    const file = path.join(out, `${s.name}.png`);
    await page.screenshot({ path: file });
    try {
      execFileSync('pngquant', ['--force', '--skip-if-larger', '--quality=70-90', '--ext', '.png', file]);
    } catch {
      // pngquant missing or no gain: keep the plain PNG.
    }
    console.log(`${file}: ${Math.round(statSync(file).size / 1024)} KiB`);
    await page.close();
    v.stop();
  }
  console.log(`to update the committed pictures: cp ${out}/view-*.png docs/images/`);
} finally {
  await browser.close();
}
