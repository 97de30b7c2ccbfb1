// Reads a COPC file with copc.js (npm `copc`, the reader of the COPC specification's authors)
// and prints one JSON object: the header's point count and bounds, the nodes of the hierarchy
// (every page followed), the points read from every node's chunk, their bounds, and the points
// found outside their node's cube.
//
//   node check-copc.js FILE.copc.laz      (with npm's `copc` on NODE_PATH)
const { Copc } = require('copc')

async function main() {
  const file = process.argv[2]
  const copc = await Copc.create(file)
  const nodes = {}
  const pending = [copc.info.rootHierarchyPage]
  let pages = 0
  while (pending.length > 0) {
    const page = pending.pop()
    const h = await Copc.loadHierarchyPage(file, page)
    pages += 1
    Object.assign(nodes, h.nodes)
    pending.push(...Object.values(h.pages))
  }
  const [cx0, cy0, cz0, cx1] = copc.info.cube
  const side = cx1 - cx0
  // Half a step of the file's scale: a point on a cube's face belongs to either side.
  const slack = Math.max(...copc.header.scale) / 2
  let points = 0
  let outside = 0
  let nonEmpty = 0
  const min = [Infinity, Infinity, Infinity]
  const max = [-Infinity, -Infinity, -Infinity]
  const byDepth = []
  for (const [key, node] of Object.entries(nodes)) {
    if (!node || node.pointCount === 0) continue
    nonEmpty += 1
    const [d, x, y, z] = key.split('-').map(Number)
    const s = side / 2 ** d
    const lo = [cx0 + x * s, cy0 + y * s, cz0 + z * s]
    const view = await Copc.loadPointDataView(file, copc, node)
    const get = ['X', 'Y', 'Z'].map((n) => view.getter(n))
    for (let i = 0; i < view.pointCount; i++) {
      for (let k = 0; k < 3; k++) {
        const v = get[k](i)
        if (v < min[k]) min[k] = v
        if (v > max[k]) max[k] = v
        if (v < lo[k] - slack || v > lo[k] + s + slack) {
          outside += 1
          break
        }
      }
    }
    points += view.pointCount
    byDepth[d] = (byDepth[d] || 0) + view.pointCount
  }
  console.log(
    JSON.stringify({
      header_points: Number(copc.header.pointCount),
      header_min: copc.header.min,
      header_max: copc.header.max,
      pages,
      nodes: Object.keys(nodes).length,
      nodes_with_points: nonEmpty,
      points,
      points_by_depth: byDepth.map((n) => n || 0),
      min,
      max,
      outside_their_node: outside,
      spacing: copc.info.spacing,
      gps_time_range: copc.info.gpsTimeRange,
    }),
  )
}

main().catch((e) => {
  console.error(e)
  process.exit(1)
})
