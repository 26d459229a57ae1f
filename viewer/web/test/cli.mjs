// Telling a command from a module: the scripts here are also imported, and `node --test test/`
// runs every file under test/ (then NODE_TEST_CONTEXT is set), where they must do nothing.

import { fileURLToPath } from 'node:url';

/** Whether the module at `url` is the command being run (not imported, not run by `node --test`). */
export function isCommand(url) {
  return process.argv[1] === fileURLToPath(url) && !process.env.NODE_TEST_CONTEXT;
}
