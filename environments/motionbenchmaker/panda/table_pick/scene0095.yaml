name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.5964549323648641, -0.6736205277910745, 0.3823109182449694]
          orientation: [0, 0, -0.4162280712944292, 0.9092602447410308]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.8385832475335734, 0.5447734730656819]
          position: [0.9664768713857506, -0.3331134009680013, 0.4323109182449693]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.1864790542612678, 0.9824589367102439]
          position: [0.947957658038469, -1.110802402537244, 0.4323109182449693]
    - primitive_poses:
        - orientation: [0, 0, -0.5766998739689915, 0.8169560914542159]
          position: [0.5953474650322441, -1.033286266822065, 0.4823109182449694]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.152176922995988, 0.9883532688808557]
          position: [0.6467686754858979, -0.3172545204374855, 0.4823109182449694]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, -0.6690511840270108, 0.7432163299820952]
          position: [0.324370912742862, -0.6405268596090037, 0.4823109182449694]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitive_poses:
        - position: [0.8238793388689516, -0.7381589293842559, 0.4823109182449694]
          orientation: [0, 0, 0.0695819442420887, 0.9975762392095607]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.692338589056839, -0.6297909966043156, -0.06768908175503069]
          orientation: [0, 0, -0.4162280712944292, 0.909260244741031]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4162280712944292, 0.909260244741031]
          position: [1.104181042257104, 0.0514363517475525, -0.06768908175503069]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.4162280712944292, 0.909260244741031]
          position: [0.4055758199477553, -1.740755251670482, -0.06768908175503069]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - position: [-0.18258172685198, -1.059527903318614, -0.06768908175503069]
          orientation: [0, 0, -0.4162280712944292, 0.909260244741031]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitive_poses:
        - position: [0.7548784311024297, -0.8446594499614648, 0.2823109182449693]
          orientation: [0, 0, -0.4162280712944292, 0.909260244741031]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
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