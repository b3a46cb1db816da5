name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.1197285876648075, -0.9321315461218378, 0.281429753005688]
          orientation: [0, 0, -0.6797686577070303, 0.7334265961902268]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.5258920546448118, 0.8505513193578963]
          position: [0.4100668563758826, -0.85839092951174, 0.3314297530056879]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - position: [0.06489169372482173, -1.358450369899174, 0.3314297530056879]
          orientation: [-0, -0, -0.874831213365504, 0.4844278564672347]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [-0.003971672359618372, -1.05586283352412, 0.381429753005688]
          orientation: [0, 0, -0.0338602333999618, 0.9994265778905922]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.008633212299373172, 0.999962733128287]
          position: [0.3665344166857692, -0.8136710585680557, 0.381429753005688]
    - primitive_poses:
        - position: [-0.1916676536238082, -0.6609007611356403, 0.381429753005688]
          orientation: [0, 0, -0.8336199884863527, 0.5523384060483324]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.3121268766199681, -1.072142232222212, 0.381429753005688]
          orientation: [0, 0, -0.8447422754680309, 0.5351733252293998]
    - id: table_leg_left_back
      primitive_poses:
        - position: [1.004590761415634, -1.522292386699579, -0.1685702469943121]
          orientation: [0, 0, -0.6797686577070304, 0.7334265961902268]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.6797686577070304, 0.7334265961902268]
          position: [0.9363445318171061, -0.6248836436256193, -0.1685702469943121]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.6905146421685129, -1.651201931496798, -0.1685702469943121]
          orientation: [0, 0, -0.6797686577070304, 0.7334265961902268]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.7587608717670407, -0.7537931884228384, -0.1685702469943121]
          orientation: [0, 0, -0.6797686577070304, 0.7334265961902268]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.1229149448242966, -1.138042787561209, 0.1814297530056879]
          orientation: [0, 0, -0.6797686577070304, 0.7334265961902268]