# expect: 28_robot_on_seat.yaml:5:5: error: actor 'robot' is a robot: only humans sit on a seat
actors:
  - name: robot
    urdf: ../files/arm.urdf
    seat: {swivel: true}
