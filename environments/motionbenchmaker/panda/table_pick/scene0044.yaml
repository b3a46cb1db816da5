robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.8421091836494817, 0.3804504007870944, 0.275264303175392]
          orientation: [0, 0, 0.1935822220669424, 0.9810840551653182]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.5479174921117408, 0.5997646497202842, 0.3252643031753919]
          orientation: [0, 0, 0.7597982527997019, 0.6501589152219022]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.3577148281307909, 0.9338308742675832]
          position: [1.305991510184853, 0.5572474744410582, 0.3252643031753919]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.140181965825707, 0.2602622111450709, 0.3752643031753919]
          orientation: [0, 0, 0.2949593173606695, 0.9555098121433019]
    - primitive_poses:
        - orientation: [0, 0, -0.3942311164333375, 0.9190113311791778]
          position: [0.5054435536143896, 0.4619238195136732, 0.3752643031753919]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6187105499431376, 0.1312173428102644, 0.3752643031753919]
          orientation: [0, 0, -0.2698234618276079, 0.9629098085736615]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.8619298734045979, 0.6808146395351431, 0.3752643031753919]
          orientation: [0, 0, -0.08432726650260808, 0.9964381125409637]
      id: Object5
    - primitive_poses:
        - position: [1.111889529506004, 1.42521550367435, -0.1747356968246081]
          orientation: [0, 0, 0.1935822220669424, 0.9810840551653182]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.2793428675666784, 1.083358727094322, -0.1747356968246081]
          orientation: [0, 0, 0.1935822220669424, 0.9810840551653182]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1935822220669424, 0.9810840551653182]
          position: [1.75761899637939, -0.1473726355443746, -0.1747356968246081]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9250723344400651, -0.4892294121244029, -0.1747356968246081]
          orientation: [0, 0, 0.1935822220669424, 0.9810840551653182]
      id: table_leg_right_front
    - primitive_poses:
        - position: [1.018480931973034, 0.4679930457749737, 0.1752643031753919]
          orientation: [0, 0, 0.1935822220669424, 0.9810840551653182]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top