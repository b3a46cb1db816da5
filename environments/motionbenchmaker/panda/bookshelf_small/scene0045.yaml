world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.6345826044923387, 0.8931571483242434, 0.5568483211062834]
          orientation: [0, 0, 0.3674093867850873, 0.9300593220339259]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.3674093867850873, 0.9300593220339259]
          position: [0.4209176687806003, 0.828746021973495, 0.5568483211062834]
    - id: Can3
      primitive_poses:
        - position: [0.6160159159942757, 0.3277024095225493, 0.5568483211062834]
          orientation: [0, 0, 0.3674093867850873, 0.9300593220339259]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3674093867850874, 0.9300593220339259]
          position: [0.9301183693352363, 0.7237937024976885, 0.4768483211062833]
    - primitive_poses:
        - orientation: [0, 0, 0.3674093867850874, 0.9300593220339259]
          position: [0.9301183693352363, 0.7237937024976885, 0.7768483211062833]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.3674093867850874, 0.9300593220339259]
          position: [1.271830894517475, 0.3587833599954825, 0.6268483211062832]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.5884058441529973, 1.088804044999895, 0.6268483211062832]
          orientation: [0, 0, 0.3674093867850874, 0.9300593220339259]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world