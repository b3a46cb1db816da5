fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.1677965665571783, 0.6013733506004414, -0.3891985935515488]
          orientation: [0, 0, 0.6031546083729395, 0.7976242965196622]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.1033598021325151, 0.6196164327989238, -0.4991985935515489]
          orientation: [0, 0, 0.6031546083729395, 0.7976242965196622]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitive_poses:
        - position: [0.1987029650114552, 0.9563799719361645, -0.1391985935515488]
          orientation: [0, 0, 0.6031546083729395, 0.7976242965196622]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.1306007058122123, 0.7158345868381355, 0.4108014064484512]
          orientation: [-0.2309545243207481, 0.3054191038783659, 0.5571853276041024, 0.7368335560929767]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [0.008016639253575, 0.2828528936616831, -0.2391985935515489]
          orientation: [0, 0, 0.6031546083729395, 0.7976242965196622]
      id: side_front
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.4401233412697558, 0.5242732699199837, -0.1391985935515488]
          orientation: [0, 0, 0.6031546083729395, 0.7976242965196622]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.6031546083729395, 0.7976242965196622]
          position: [-0.2334037370047256, 0.714959595677864, -0.1391985935515488]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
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