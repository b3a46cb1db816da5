allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.26307499757421, 0.9647753861139542]
          position: [0.8287328065720713, -0.450414309072263, 0.2778220701504749]
    - primitive_poses:
        - orientation: [0, 0, 0.06384973452132846, 0.9979595239294807]
          position: [0.9305552109277714, -0.08200057954534812, 0.3278220701504748]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.32634347606053, -0.7996147401967306, 0.3278220701504748]
          orientation: [0, 0, 0.4312093120251402, 0.9022519211521831]
    - primitive_poses:
        - orientation: [0, 0, 0.1916113862115479, 0.9814708740834285]
          position: [0.876018212939236, -0.7894246481994656, 0.3778220701504749]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.8441134751005127, -0.1304574451610132, 0.3778220701504749]
          orientation: [0, 0, -0.4046924282753602, 0.9144528629167238]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.610343433182213, -0.6040361512518937, 0.3778220701504749]
          orientation: [0, 0, -0.08977508587152472, 0.9959620645168973]
    - primitive_poses:
        - position: [1.078940868521835, -0.2927847823433165, 0.3778220701504749]
          orientation: [0, 0, -0.2119149825569626, 0.9772881049966188]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitive_poses:
        - position: [1.841364509667719, -0.07578001978767109, -0.1721779298495252]
          orientation: [0, 0, -0.26307499757421, 0.9647753861139542]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.26307499757421, 0.9647753861139542]
          position: [1.065939727495326, 0.3810748884631838, -0.1721779298495252]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9784163496383265, -1.540471275002191, -0.1721779298495252]
          orientation: [0, 0, -0.26307499757421, 0.9647753861139542]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.2029915674659333, -1.083616366751336, -0.1721779298495252]
          orientation: [0, 0, -0.26307499757421, 0.9647753861139542]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [1.022178038566826, -0.5796981932695037, 0.1778220701504748]
          orientation: [0, 0, -0.26307499757421, 0.9647753861139542]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]