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
        - orientation: [0, 0, -0.3173688022425832, 0.9483021898968219]
          position: [0.7566643385823264, -0.5485884664796461, 0.218355023616344]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6540474251174446, 0.7564535449697097]
          position: [0.9106181285281896, -0.1123058073563925, 0.2683550236163439]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [1.04379194198685, -0.8411011593435743, 0.2683550236163439]
          orientation: [0, 0, 0.08205100615070277, 0.9966281314460561]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.6007018442394547, 0.7994731354631736]
          position: [0.7418798095648059, -0.7393528326777624, 0.3183550236163439]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.008673460757840912, 0.9999623848317906]
          position: [0.804159819839902, -0.2800871756099079, 0.3183550236163439]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.4595505628552234, -0.4723884259955876, 0.3183550236163439]
          orientation: [0, 0, -0.3854097389065496, 0.9227455408486053]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.3380092812257377, 0.9411427765250393]
          position: [0.9800563771389357, -0.4167802762868589, 0.3183550236163439]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.793250956973265, -0.2467562290898043, -0.2316449763836561]
          orientation: [0, 0, -0.3173688022425833, 0.9483021898968219]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.3173688022425833, 0.9483021898968219]
          position: [1.07455227891967, 0.2949745252190275, -0.2316449763836561]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [0.7699817543899161, -1.604298176524372, -0.2316449763836561]
          orientation: [0, 0, -0.3173688022425833, 0.9483021898968219]
    - primitive_poses:
        - position: [0.05128307633632159, -1.06256742221554, -0.2316449763836561]
          orientation: [0, 0, -0.3173688022425833, 0.9483021898968219]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3173688022425833, 0.9483021898968219]
          position: [0.9222670166547932, -0.6546618256526719, 0.1183550236163439]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
robot_model_name: panda