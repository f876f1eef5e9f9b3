namespace crashspeed::ui {}
