# An OPC UA mapping for a generic robot controller: what a user with a real cell writes.
#
# Robot controllers and PLCs expose their data and functions as OPC UA servers,
# each with its own address space. This mapping binds the cell model's frames
# (frames.yaml, blearn.yaml) to a hypothetical controller server whose
# namespace 2 holds a Robot object and an IO object; copy it, change the node ids
# to your server's (`cellsup cell show --cell ENDPOINT --mapping FILE` lists the
# ones it lacks) and give it to `cellsup run --cell ENDPOINT --mapping FILE`.
#
# Node ids are standard OPC UA text (ns=2;s=Robot.Position, ns=3;i=1012). A
# variable entry says which variable a slot is read from (read:) and written
# to (write:). A method entry names the method node (call:) and its object
# (object:); inputs: the parameters passed as input arguments, in this order;
# options: false (a real controller's methods take typed inputs, no JSON text);
# answer: value (the first output is the answer's value).
opcua:
  generic-robot:
    doc: a generic OPC UA robot controller with a force-monitoring function block
    frames:
      scara_1:
        current_position: {read: "ns=2;s=Robot.Position"}
      scara_ctrl_1:
        move_wc: {call: "ns=2;s=Robot.MoveLinear", object: "ns=2;s=Robot", inputs: [x, y, z, q],
                  options: false, answer: value}
        move_guarded: {call: "ns=2;s=Robot.MoveUntil", object: "ns=2;s=Robot", inputs: [x, y, z, q, until],
                       options: false, answer: value}
        hardhome: {call: "ns=2;s=Robot.Home", object: "ns=2;s=Robot", inputs: [], options: false, answer: value}
        speed: {read: "ns=2;s=Robot.SpeedOverride", write: "ns=2;s=Robot.SpeedOverride"}
        acceleration: {read: "ns=2;s=Robot.AccelerationOverride", write: "ns=2;s=Robot.AccelerationOverride"}
        output: {read: "ns=2;s=IO.DigitalOutputs", write: "ns=2;s=IO.DigitalOutputs"}
        robot_errors: {read: "ns=2;s=Robot.ActiveAlarms", encoding: json}
      gripper_1:
        gripper_state: {read: "ns=2;s=Gripper1.State"}
        grip: {call: "ns=2;s=Gripper1.Command", object: "ns=2;s=Gripper1", inputs: [command], options: false,
               answer: value}
      tool_magazine_1:
        tool_on_wrist: {read: "ns=2;s=ToolChanger.ToolOnWrist"}
        exchange_tool: {call: "ns=2;s=ToolChanger.Exchange", object: "ns=2;s=ToolChanger", inputs: [tool],
                        options: false, answer: value}
      feeder_1:
        part_present: {read: "ns=2;s=IO.Feeder1PartPresent"}
        stock: {read: "ns=2;s=IO.Feeder1StockOk"}
        problem: {read: "ns=2;s=IO.Feeder1Fault"}
        feed: {call: "ns=2;s=Feeder1.Feed", object: "ns=2;s=Feeder1", inputs: [], options: false, answer: value}
      fixture_1:
        jig_present: {read: "ns=2;s=IO.JigPresent"}
      ft_sensor_1:
        reading: {read: "ns=2;s=ForceTorque.Sample"}
        signal: {read: "ns=2;s=ForceTorque.SignalStatus"}
    services:
      # the force-monitoring function block beside the controller (the low-level monitor)
      low_level_monitor:
        DEFINE_PROFILE: {call: "ns=2;s=Monitor.DefineProfile", object: "ns=2;s=Monitor", inputs: [name, low, high],
                         options: false, answer: value}
        MONITOR_PROFILE: {call: "ns=2;s=Monitor.SelectProfile", object: "ns=2;s=Monitor", inputs: [name],
                          options: false, answer: value}
        DEFINE_CONDITION: {call: "ns=2;s=Monitor.DefineCondition", object: "ns=2;s=Monitor",
                           inputs: [name, channel, op, threshold], options: false, answer: value}
        START_EVALUATION: {call: "ns=2;s=Monitor.Enable", object: "ns=2;s=Monitor", inputs: [name], options: false,
                           answer: value}
        STOP_EVALUATION: {call: "ns=2;s=Monitor.Disable", object: "ns=2;s=Monitor", inputs: [name], options: false,
                          answer: value}
        CONSULT_SENSOR: {call: "ns=2;s=Monitor.Consult", object: "ns=2;s=Monitor", inputs: [sensor], options: false,
                         answer: value}
        GET_BEHAVIOR: {call: "ns=2;s=Monitor.GetBehavior", object: "ns=2;s=Monitor", inputs: [], options: false}
    deviation: "ns=2;s=Monitor.Deviation"
    diagnostics: "ns=2;s=Robot.LastFault"
