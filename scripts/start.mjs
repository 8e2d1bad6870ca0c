// `npm start`: installs what is missing (not Chromium), builds pkg/ and
// dist/, then serves dist/ on 127.0.0.1 (PORT, else 8080, else a free port)
// until interrupted.

import { build } from './build.mjs';
import { serveForever } from './serve.mjs';
import { setup } from './setup.mjs';
import { main } from './util.mjs';

main(async () => {
  await setup();
  await build();
  await serveForever();
});
