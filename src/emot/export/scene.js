/* The scene emot's pages draw (report.html, play.html): the shapes of emot.export.geometry
   as three.js meshes, one group per body, MuJoCo's Z-up world turned to three.js's Y-up.
   emotScene(holder, shapes, bodyIds) -> {renderer, scene, world, groups, meshes, resize}:
   groups[bodyId] is posed by the page each frame; meshes[name] is each named shape. */
function emotScene(holder, shapes, bodyIds) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  holder.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdde3ea);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.7);
  sun.position.set(-2, 6, 4);
  scene.add(sun);
  const world = new THREE.Group();
  world.rotation.x = -Math.PI / 2;
  scene.add(world);
  const groups = {}, meshes = {};
  for (const id of bodyIds) { groups[id] = new THREE.Group(); world.add(groups[id]); }
  for (const s of shapes) {
    const g = emotGeometry(s);
    if (!g) continue;
    const mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({
      color: new THREE.Color(s.rgba[0], s.rgba[1], s.rgba[2]), transparent: s.rgba[3] < 1,
      opacity: s.rgba[3], side: THREE.DoubleSide }));
    mesh.position.set(s.pos[0], s.pos[1], s.pos[2]);
    mesh.quaternion.set(s.quat[1], s.quat[2], s.quat[3], s.quat[0]);
    (s.body === 0 ? world : groups[s.body]).add(mesh);
    meshes[s.name] = mesh;
    if (s.kind === "plane") {  // grid lines give the floor depth
      const size = Math.max(Math.min(s.size[0], s.size[1]), 1);
      const grid = new THREE.GridHelper(2 * size, 2 * Math.round(size), 0x8a96a3, 0xa9b3bd);
      grid.rotation.x = Math.PI / 2;
      grid.position.set(s.pos[0], s.pos[1], s.pos[2] + 0.002);
      world.add(grid);
    }
  }
  function resize(camera) {  // the canvas fills its holder; the camera keeps its aspect
    const w = holder.clientWidth, h = holder.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  return { renderer, scene, world, groups, meshes, resize };
}

function emotGeometry(s) {
  const [a, b, c] = s.size;
  if (s.kind === "box") return new THREE.BoxGeometry(2 * a, 2 * b, 2 * c);
  if (s.kind === "sphere") return new THREE.SphereGeometry(a, 24, 16);
  if (s.kind === "ellipsoid") { const g = new THREE.SphereGeometry(1, 24, 16); g.scale(a, b, c); return g; }
  if (s.kind === "capsule") { const g = new THREE.CapsuleGeometry(a, 2 * b, 8, 16); g.rotateX(Math.PI / 2); return g; }
  if (s.kind === "cylinder") { const g = new THREE.CylinderGeometry(a, a, 2 * b, 24); g.rotateX(Math.PI / 2); return g; }
  if (s.kind === "plane") return new THREE.PlaneGeometry(2 * a, 2 * b);
  return null;
}
