robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
      primitive_poses:
        - position: [0.8588838910053501, -0.7360977674230702, 0.342499210984627]
          orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7661419601951552, -0.3836293938213326, 0.342499210984627]
          orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
          position: [0.547333688583865, -0.4070693892033357, 0.342499210984627]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.056677234415286, -0.4608161984581168, 0.2624992109846269]
          orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.056677234415286, -0.4608161984581168, 0.562499210984627]
          orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8976970034524336, -0.9348681852306627, 0.4124992109846268]
          orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
      id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
    - primitive_poses:
        - position: [1.215657465378138, 0.0132357883144292, 0.4124992109846268]
          orientation: [0, 0, -0.1610838701653707, 0.9869407210023031]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
robot_model_name: panda
name: ""