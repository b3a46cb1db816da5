allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.8461667168171634, 0.1852965241499221, 0.3754244145601063]
          orientation: [0, 0, 0.0524218855054277, 0.9986250276855952]
    - primitive_poses:
        - position: [0.6929257012763241, 0.6546302472992698, 0.4254244145601062]
          orientation: [0, 0, -0.2921267571340787, 0.956379609656295]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.456929880055923, 0.3196607760981265, 0.4254244145601062]
          orientation: [0, 0, 0.6066727638510853, 0.7949516699782984]
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, -0.500836935821253, 0.8655416591459814]
          position: [1.092502303809174, -0.03942185382829699, 0.4754244145601063]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.6334597159634374, 0.439807254639185, 0.4754244145601063]
          orientation: [0, 0, 0.02447510099697458, 0.9997004398474514]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.6173620228276381, -0.1221500480196915, 0.4754244145601063]
          orientation: [0, 0, 0.07507444333089514, 0.9971779319452252]
    - primitive_poses:
        - orientation: [0, 0, -0.5176646289545543, 0.8555836206527937]
          position: [0.9678924214787468, 0.4165706619818222, 0.4754244145601063]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.0524218855054277, 0.9986250276855952]
          position: [1.442942038860938, 1.107599075832927, -0.07457558543989379]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.0524218855054277, 0.9986250276855952]
          position: [0.547888536204837, 1.013369423477387, -0.07457558543989379]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.0524218855054277, 0.9986250276855952]
          position: [1.62093138219918, -0.5830575402952634, -0.07457558543989379]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.725877879543079, -0.6772871926508033, -0.07457558543989379]
          orientation: [0, 0, 0.0524218855054277, 0.9986250276855952]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.0524218855054277, 0.9986250276855952]
          position: [1.084409959202008, 0.2151559415910617, 0.2754244145601062]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world