robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4762802433333986, 0.8792935401845499]
          position: [0.5268272843683661, 0.7400179940187637, 0.3616124775462733]
    - primitive_poses:
        - orientation: [0, 0, -0.1817533228580468, 0.983344156249509]
          position: [0.1128155305399021, 0.7987247333230419, 0.4116124775462732]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [0.797101374478081, 1.140787099236939, 0.4116124775462732]
          orientation: [0, 0, 0.9355558092893975, 0.3531788890985141]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.1504584681212181, 0.988616330722195]
          position: [0.7832509118177113, 0.8604486620285821, 0.4616124775462733]
    - primitive_poses:
        - position: [0.2680951705644923, 0.714906675957876, 0.4616124775462733]
          orientation: [0, 0, 0.8983427170400367, 0.4392953024346207]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.6268644513253899, 0.4916958579135364, 0.4616124775462733]
          orientation: [0, 0, -0.06501084726517412, 0.9978845573200661]
      id: Object4
    - primitive_poses:
        - position: [0.4512940745231347, 0.9446036106429364, 0.4616124775462733]
          orientation: [0, 0, 0.4574109936622032, 0.8892554092480719]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [0.1393428886260648, 1.783804743443967, -0.08838752245372677]
          orientation: [0, 0, 0.4762802433333986, 0.8792935401845499]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.3523399450324367, 1.029982489138917, -0.08838752245372677]
          orientation: [0, 0, 0.4762802433333986, 0.8792935401845499]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.4762802433333986, 0.8792935401845499]
          position: [1.563229368980047, 0.8550705020890192, -0.08838752245372677]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4762802433333986, 0.8792935401845499]
          position: [1.071546535321545, 0.1012482477839698, -0.08838752245372677]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.4762802433333986, 0.8792935401845499]
          position: [0.6054447119738052, 0.9425264956139682, 0.2616124775462732]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""