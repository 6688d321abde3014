// A mesh to draw in place of a body's glyph: glTF/GLB, OBJ or STL read with three.js's loaders
// from a URL or a dropped File. Units: glTF is in metres by its specification and is scaled by
// 1000; OBJ and STL carry no unit and are taken as millimetres, QTM's unit. The mesh sits in the
// body's frame (X forward, Y left, Z up; a glTF's Y-up is turned to Z-up). STL and OBJ without
// materials are drawn in the body's colour.
import * as THREE from 'three';

export const MESH_EXTENSIONS = ['glb', 'gltf', 'obj', 'stl'];

const extensionOf = (name) => String(name).split(/[?#]/)[0].split('.').pop().toLowerCase();

// An Error whose message names the mesh and what to do.
const meshError = (name, why) => new Error(`The mesh ${name} could not be used: ${why}`);

async function bytesOf(source) {
  if (typeof source === 'string') {
    const res = await fetch(source);
    if (!res.ok) throw new Error(`the address answered ${res.status}`);
    return res.arrayBuffer();
  }
  return source.arrayBuffer();
}

// Reads `source` (a URL or a File/Blob; `name` gives its extension) into a THREE.Group in the
// body's frame, in mm. Rejects with an Error naming the file.
export async function loadMesh(source, name = typeof source === 'string' ? source : source?.name ?? '', color = '#a5d8ff') {
  const ext = extensionOf(name);
  if (!MESH_EXTENSIONS.includes(ext)) throw meshError(name, `.${ext} is not a mesh format read here (glTF/GLB, OBJ or STL).`);
  let buffer;
  try {
    buffer = await bytesOf(source);
  } catch (e) {
    throw meshError(name, e.message);
  }
  const root = new THREE.Group();
  const plain = () => new THREE.MeshLambertMaterial({ color, side: THREE.DoubleSide });
  try {
    if (ext === 'stl') {
      const { STLLoader } = await import('three/examples/jsm/loaders/STLLoader.js');
      const geom = new STLLoader().parse(buffer);
      if (!geom.attributes.position?.count) throw new Error('it holds no triangles.');
      if (!geom.attributes.normal) geom.computeVertexNormals();
      root.add(new THREE.Mesh(geom, plain()));
    } else if (ext === 'obj') {
      const { OBJLoader } = await import('three/examples/jsm/loaders/OBJLoader.js');
      const obj = new OBJLoader().parse(new TextDecoder().decode(buffer));
      obj.traverse((o) => {
        if (o.isMesh) o.material = plain();
      });
      root.add(obj);
    } else {
      const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
      const gltf = await new GLTFLoader().parseAsync(buffer, typeof source === 'string' ? new URL('.', new URL(source, location.href)).href : '');
      const scene = gltf.scene;
      scene.rotation.x = Math.PI / 2; // glTF Y up -> Z up
      scene.scale.setScalar(1000); // metres -> mm
      root.add(scene);
    }
  } catch (e) {
    throw meshError(name, e.message || String(e));
  }
  let meshes = 0;
  root.traverse((o) => (meshes += o.isMesh ? 1 : 0));
  if (!meshes) throw meshError(name, 'it holds no mesh.');
  root.name = name;
  return root;
}

// Releases the geometries, materials and textures under `object`.
export function disposeMesh(object) {
  object?.traverse((o) => {
    o.geometry?.dispose();
    for (const m of [o.material].flat()) {
      if (!m) continue;
      for (const v of Object.values(m)) if (v?.isTexture) v.dispose();
      m.dispose();
    }
  });
}

// The `mesh=BODY:URL` entries of a link: [{ body, url }] (BODY is a body's name; it may not hold ':').
export function parseMeshLinks(values) {
  return values
    .map((v) => {
      const k = String(v).indexOf(':');
      return k > 0 ? { body: v.slice(0, k), url: v.slice(k + 1) } : null;
    })
    .filter((m) => m && m.url);
}
