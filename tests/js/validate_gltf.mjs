// Validates a .glb with the Khronos glTF validator; prints its JSON report.
// usage: node validate_gltf.mjs FILE.glb   (gltf-validator from tests/js/node_modules)
import { readFile } from "node:fs/promises";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const validator = require("gltf-validator");
const data = new Uint8Array(await readFile(process.argv[2]));
const report = await validator.validateBytes(data, { maxIssues: 100 });
console.log(JSON.stringify(report));
