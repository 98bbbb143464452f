// Finds the npm packages that setup.sh installed outside the source tree.
//
// The scripts live in tests/visual/ but node_modules lives in CACHE_DIR (under the
// build directory), where Node's own resolution would never look. Each script takes
// `--deps CACHE_DIR` (or the environment variable ODYN_VISUAL_DEPS) and loads the
// packages from CACHE_DIR/node_modules through createRequire.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

// Splits argv into positional arguments and --name value options; --deps is taken
// out here so that every script accepts it the same way.
export function parseArgs(argv, optionNames) {
  const positional = [];
  const options = {};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a.startsWith('--')) {
      const name = a.slice(2);
      if (name !== 'deps' && !optionNames.includes(name)) throw new Error(`unknown option ${a}`);
      if (i + 1 >= argv.length) throw new Error(`option ${a} needs a value`);
      options[name] = argv[++i];
    } else {
      positional.push(a);
    }
  }
  return { positional, options };
}

export function nodeModulesDir(options) {
  const root = options.deps || process.env.ODYN_VISUAL_DEPS;
  if (!root) throw new Error('no packages: pass --deps CACHE_DIR (or set ODYN_VISUAL_DEPS), after tests/visual/setup.sh CACHE_DIR');
  const dir = path.resolve(root, 'node_modules');
  for (const pkg of ['gltf-validator', 'three', 'playwright-core']) {
    if (!fs.existsSync(path.join(dir, pkg, 'package.json')))
      throw new Error(`${pkg} is not installed in ${dir}: run tests/visual/setup.sh ${root}`);
  }
  return dir;
}

export function requireFrom(dir) {
  return createRequire(path.join(dir, 'noop.js'));
}

// Runs main() and turns any exception into a one-line failure with exit code 1,
// so that CTest sees a clean message rather than a stack trace on usage errors.
export function runMain(name, main) {
  main().then(
    (code) => process.exit(code ?? 0),
    (err) => {
      console.error(`${name}: FAIL: ${err && err.message ? err.message : err}`);
      if (process.env.ODYN_VISUAL_DEBUG && err && err.stack) console.error(err.stack);
      process.exit(1);
    });
}
