robot_model_name: panda
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.7329644080455652, 0.4792770466853145, 0.2846718479943453]
          orientation: [0, 0, 0.1804820213157169, 0.983578283606238]
    - primitive_poses:
        - orientation: [0, 0, 0.3171281962122358, 0.9483826797064431]
          position: [0.6168360795584584, 0.7593082515627981, 0.3346718479943452]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [1.259339719535514, 0.5564289513533955, 0.3346718479943452]
          orientation: [0, 0, -0.4960244902921733, 0.868308531013251]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4683085527830717, 0.8835649944346059]
          position: [1.11040224552967, 0.3648194448571485, 0.3846718479943453]
      id: Object2
    - primitive_poses:
        - position: [0.5778114982988595, 0.5821429078360828, 0.3846718479943453]
          orientation: [0, 0, -0.4714654706699062, 0.8818845218995535]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.1257044788442494, 0.9920677315579294]
          position: [0.6056283206173009, 0.2505488138448061, 0.3846718479943453]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.4504413951841, 0.8928059976862843]
          position: [0.8871673715884687, 0.8202880521613232, 0.3846718479943453]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1804820213157169, 0.983578283606238]
          position: [1.076967772059045, 1.487813160898093, -0.1653281520056547]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1804820213157169, 0.983578283606238]
          position: [0.2356005400918173, 1.168280406752598, -0.1653281520056547]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.1804820213157169, 0.983578283606238]
          position: [1.680529641000536, -0.1014360550400037, -0.1653281520056547]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8391624090333082, -0.4209688091854988, -0.1653281520056547]
          orientation: [0, 0, 0.1804820213157169, 0.983578283606238]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.1804820213157169, 0.983578283606238]
          position: [0.9580650905461767, 0.533422175856297, 0.1846718479943452]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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