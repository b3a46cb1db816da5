robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.0941593211759273, 0.9955571416225633]
          position: [0.854369475746351, 0.2800657801000946, 0.3234340002233432]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2452391895914645, 0.9694626036565421]
          position: [0.8263087953333398, 0.6421716756928981, 0.3734340002233431]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.2855033974330473, 0.9583776969724345]
          position: [1.355407766483112, 0.4276590601627874, 0.3734340002233431]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2949811983582954, 0.9555030573551839]
          position: [1.044145485442468, 0.1495317175826872, 0.4234340002233432]
    - primitive_poses:
        - position: [0.6059044168826523, 0.5316469599121592, 0.4234340002233432]
          orientation: [0, 0, 0.6484417835313094, 0.7612642467440163]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.6338441852759875, 0.08859433382862933, 0.4234340002233432]
          orientation: [0, 0, 0.2621041375824451, 0.9650395955929284]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.7192018318871097, 0.69480121258546]
          position: [0.9891699571984323, 0.6269922923969447, 0.4234340002233432]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [1.370549191542018, 1.283542672106123, -0.1265659997766569]
          orientation: [0, 0, 0.0941593211759273, 0.9955571416225633]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4865079515177787, 1.114808899741474, -0.1265659997766569]
          orientation: [0, 0, 0.0941593211759273, 0.9955571416225633]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.0941593211759273, 0.9955571416225633]
          position: [1.68926853934191, -0.3863130034952181, -0.1265659997766569]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8052272993176708, -0.5550467758598669, -0.1265659997766569]
          orientation: [0, 0, 0.0941593211759273, 0.9955571416225633]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.0941593211759273, 0.9955571416225633]
          position: [1.087888245429845, 0.364247948123128, 0.2234340002233431]
      id: table_top
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world