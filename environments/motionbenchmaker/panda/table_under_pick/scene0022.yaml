fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8526885377282645, 0.1716134469335636, 0.3879150761755251]
          orientation: [0, 0, 0.05850500705215283, 0.9982871150875521]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [0.6449686825775254, 0.4347256396828472, 0.4379150761755251]
          orientation: [0, 0, 0.08475792656283106, 0.9964015726025174]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.725461046367746, 0.688263227408682]
          position: [1.455308455150339, 0.2072004477597307, 0.4379150761755251]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.25554956526273, 0.9667959555635458]
          position: [1.03316847194837, 0.03844579871522247, 0.4879150761755251]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.4841035783797661, 0.8750107001630927]
          position: [0.6248215939707471, 0.3213120277015153, 0.4879150761755251]
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.5480719578556549, 0.8364311860591218]
          position: [0.750167262547264, -0.1128094372870579, 0.4879150761755251]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3924090937517742, 0.9197907931377175]
          position: [1.050920232449808, 0.3522918130924199, 0.4879150761755251]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.05850500705215283, 0.9982871150875521]
          position: [1.41126964601741, 1.076417336996077, -0.06208492382447492]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05850500705215283, 0.9982871150875521]
          position: [0.5174307505477198, 0.9712887065211897, -0.06208492382447492]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.609845948025529, -0.6119450211133369, -0.06208492382447492]
          orientation: [0, 0, 0.05850500705215283, 0.9982871150875521]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.05850500705215283, 0.9982871150875521]
          position: [0.7160070525558395, -0.7170736515882239, -0.06208492382447492]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.05850500705215283, 0.9982871150875521]
          position: [1.063638349286625, 0.1796718427039264, 0.287915076175525]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]