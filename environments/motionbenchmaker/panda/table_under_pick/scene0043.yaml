robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.8497610424180382, 0.3005076345813481, 0.275522843229735]
          orientation: [0, 0, 0.07381998355652951, 0.9972715828838771]
    - primitive_poses:
        - orientation: [0, 0, -0.2931374268818453, 0.9560703159083493]
          position: [0.7617328876059866, 0.7673750537932638, 0.325522843229735]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4477620130114985, 0.8941527720159966]
          position: [1.275089199911425, 0.4308408379168589, 0.325522843229735]
      id: Object1
    - primitive_poses:
        - position: [1.133134256690595, 0.06367918655562749, 0.375522843229735]
          orientation: [0, 0, -0.1711372212753595, 0.9852472032409677]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1480609238196205, 0.9889782418423979]
          position: [0.5503312701412217, 0.4608918326485413, 0.375522843229735]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.4599676735202621, 0.8879356616987277]
          position: [0.7102858601871005, 0.002838489465935568, 0.375522843229735]
    - primitive_poses:
        - orientation: [0, 0, 0.6224598063150983, 0.7826517677244269]
          position: [0.9310023585081484, 0.5990187078423899, 0.375522843229735]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.373742771083132, 1.242991652096317, -0.174477156770265]
          orientation: [0, 0, 0.07381998355652951, 0.9972715828838771]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.4835516730332476, 1.11047822276653, -0.174477156770265]
          orientation: [0, 0, 0.07381998355652951, 0.9972715828838771]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.07381998355652951, 0.9972715828838771]
          position: [1.624045915372731, -0.4384804219979093, -0.174477156770265]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7338548173228462, -0.5709938513276968, -0.174477156770265]
          orientation: [0, 0, 0.07381998355652951, 0.9972715828838771]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [1.053798794202989, 0.3359989003843104, 0.1755228432297349]
          orientation: [0, 0, 0.07381998355652951, 0.9972715828838771]
name: ""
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