// Drive the served cell from node-opcua, an OPC UA implementation independent of asyncua:
// browse the address space, read sensor variables, call a guarded move. Prints one JSON line.
// usage: node drive_cell.js ENDPOINT
const { OPCUAClient, MessageSecurityMode, SecurityPolicy, DataType, AttributeIds, BrowseDirection } = require("node-opcua");

async function main() {
  const endpoint = process.argv[2];
  const client = OPCUAClient.create({
    endpointMustExist: false,
    securityMode: MessageSecurityMode.None,
    securityPolicy: SecurityPolicy.None,
    connectionStrategy: { maxRetry: 2, initialDelay: 200, maxDelay: 1000 },
  });
  await client.connect(endpoint);
  const session = await client.createSession();
  const ns = (await session.readNamespaceArray()).indexOf("urn:cellsup:blearn-sim");
  const objects = await session.browse({ nodeId: "ns=0;i=85", browseDirection: BrowseDirection.Forward,
                                         resultMask: 63 });
  const names = objects.references.map((r) => r.browseName.name);
  const feeder = await session.browse(`ns=${ns};s=feeder_1`);
  const reads = {};
  for (const id of ["feeder_1.part_present", "tool_magazine_1.tool_on_wrist", "scara_1.current_position",
                    "ft_sensor_1.signal"]) {
    const dv = await session.read({ nodeId: `ns=${ns};s=${id}`, attributeId: AttributeIds.Value });
    const v = dv.value.value;
    reads[id] = (v && typeof v === "object" && "length" in v) ? Array.from(v) : v;
  }
  const call = await session.call({
    objectId: `ns=${ns};s=scara_ctrl_1`,
    methodId: `ns=${ns};s=scara_ctrl_1.move_wc`,
    inputArguments: [
      { dataType: DataType.Double, value: 0.35 }, { dataType: DataType.Double, value: 0.1 },
      { dataType: DataType.Double, value: 0.38 }, { dataType: DataType.Double, value: 0.0 },
      { dataType: DataType.String, value: "{}" },
    ],
  });
  const answer = JSON.parse(call.outputArguments[0].value);
  const after = await session.read({ nodeId: `ns=${ns};s=scara_1.current_position`, attributeId: AttributeIds.Value });
  console.log("RESULT " + JSON.stringify({ objects: names, feeder: feeder.references.map((r) => r.browseName.name), reads,
                               call_status: call.statusCode.name, answer: { status: answer.status, samples: answer.samples },
                               after: Array.from(after.value.value) }));
  await session.close();
  await client.disconnect();
}
main().catch((e) => { console.error(String(e)); process.exit(1); });
